/**
 * @class   vtkPartialPreIntegrationRepresentation
 * @brief   ParaView volume representation of unstructured grids drawn by
 *          vtkPartialPreIntegrationMapper.
 *
 * ParaView's vtkUnstructuredGridVolumeRepresentation with our mapper
 * registered (AddVolumeMapper) under GetMapperName() and made the active one. All of
 * the stock behaviour is inherited unchanged: the input is merged and
 * tetrahedralized by vtkVolumeRepresentationPreprocessor (any cell type,
 * composite inputs), the view is asked for ordered compositing (translucent
 * volumes in parallel), the colour/opacity transfer functions and the unit
 * distance go to the vtkVolumeProperty, and interaction uses the LOD
 * geometry (a translucent surface) of the base class.
 *
 * The mapper's settings are forwarded one to one. To add one: a Set/Get pair
 * here, one vtkPPIForwardSettingMacro line in the .cxx and one property block
 * in Plugin/PartialPreIntegration.xml (see docs/paraview.md).
 *
 * @sa vtkPartialPreIntegrationMapper vtkUnstructuredGridVolumeRepresentation
 */
#ifndef vtkPartialPreIntegrationRepresentation_h
#define vtkPartialPreIntegrationRepresentation_h

#include "vtkPartialPreIntegrationParaViewModule.h" // for export macro
#include "vtkSmartPointer.h" // for LODVolume
#include "vtkUnstructuredGridVolumeRepresentation.h"

#include <set>    // for std::set
#include <string> // for std::string

class vtkDataSet;
class vtkPartialPreIntegrationMapper;

class VTKPARTIALPREINTEGRATIONPARAVIEW_EXPORT vtkPartialPreIntegrationRepresentation
  : public vtkUnstructuredGridVolumeRepresentation
{
public:
  static vtkPartialPreIntegrationRepresentation* New();
  vtkTypeMacro(vtkPartialPreIntegrationRepresentation, vtkUnstructuredGridVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Name under which the mapper is registered with AddVolumeMapper.
  static const char* GetMapperName() { return "Partial Pre-Integration"; }

  ///@{
  /**
   * Forwarded to vtkPartialPreIntegrationMapper::SetIntegrationMode:
   * 0 average colour and attenuation, 1 partial pre-integration (default),
   * 2 exact (Psi in closed form).
   * A value the mapper does not accept is reported as an error.
   */
  void SetIntegrationMode(int mode);
  int GetIntegrationMode();
  ///@}

  ///@{
  /**
   * Forwarded to vtkPartialPreIntegrationMapper::SetPsiTableSize: N of the
   * N x N Psi table, 2..4096, default 512.
   */
  void SetPsiTableSize(int n);
  int GetPsiTableSize();
  ///@}

  ///@{
  /// Forwarded to the mapper's settings of the same names (see
  /// vtkPartialPreIntegrationMapper).
  void SetSplitAtTransferFunctionNodes(bool split);
  bool GetSplitAtTransferFunctionNodes();
  void SetAttenuationConvention(int convention);
  int GetAttenuationConvention();
  void SetDepthSortMode(int mode);
  int GetDepthSortMode();
  void SetPerPixelOverlaps(bool on);
  bool GetPerPixelOverlaps();
  void SetImageSampleDistance(double distance);
  double GetImageSampleDistance();
  void SetInteractiveImageSampleDistance(double distance);
  double GetInteractiveImageSampleDistance();
  void SetIsosurfacesInVolume(bool on);
  bool GetIsosurfacesInVolume();
  void SetIsosurfaceOpacity(double opacity);
  double GetIsosurfaceOpacity();
  void SetBlendMode(int mode);
  int GetBlendMode();
  ///@}

  ///@{
  /**
   * The isosurface values and shading of the volume property, with the
   * signatures of vtkImageVolumeRepresentation's (the stock "Isosurfaces" and
   * "Shade" properties of image volumes): the mapper draws the surfaces with
   * IsosurfacesInVolume on or BlendMode 5 (vtkVolumeMapper::ISOSURFACE_BLEND),
   * lit when Shade is on.
   */
  void SetIsosurfaceValue(int i, double value);
  void SetNumberOfIsosurfaces(int number);
  void SetShade(bool shade);
  ///@}

  /**
   * Only GetMapperName() is accepted (the stock mappers belong to the stock
   * "Volume" representation); any other name is reported as an error and the
   * partial pre-integration mapper stays active.
   */
  void SetActiveVolumeMapper(const char* name) override;

  /// The mapper (always the active volume mapper of this representation).
  vtkPartialPreIntegrationMapper* GetPartialPreIntegrationMapper() { return this->Mapper; }

  ///@{
  /**
   * Interactive frames of a large mesh (where ParaView's view renders its
   * LOD: the data above the view's LOD Threshold) draw, instead of the stock
   * outline, a coarse volume: the mesh resampled on a grid of about
   * VolumeLODCells tetrahedra (all point arrays, cells only where every corner
   * lies in the mesh), rendered by a second mapper with the same settings.
   * Still frames are unchanged. Off (0) or a mesh with fewer cells: the outline.
   */
  void SetVolumeLOD(bool on);
  vtkGetMacro(VolumeLOD, bool);
  void SetVolumeLODCells(int cells);
  vtkGetMacro(VolumeLODCells, int);
  vtkPartialPreIntegrationMapper* GetLODVolumeMapper() { return this->LODVolumeMapper; }
  ///@}

  /**
   * The superclass's, and the volume LOD: REQUEST_UPDATE_LOD makes the coarse
   * mesh (VolumeLOD) the view's LOD piece, and a REQUEST_RENDER for an LOD
   * frame gives the actor the LOD volume mapper on it for that frame.
   */
  int ProcessViewRequest(
    vtkInformationRequestKey* request, vtkInformation* inInfo, vtkInformation* outInfo) override;

protected:
  vtkPartialPreIntegrationRepresentation();
  ~vtkPartialPreIntegrationRepresentation() override;

  /// Unstructured grids, structured grids and composites of them.
  int FillInputPortInformation(int port, vtkInformation* info) override;

  /**
   * The superclass's, which with Use Separate Opacity Array appends the
   * coloured value and the opacity array's component as one 2-component
   * array (the mapper's dependent components). An opacity array that is
   * missing or has another number of tuples than the coloured array is not
   * appended (the superclass would read past it): SeparateOpacityError says
   * why, and nothing is drawn. A composite input is checked block by block
   * (one message: how many blocks fail, and the first one's problem).
   */
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /**
   * Why the separate opacity array of one data set (the input, or a block of
   * a composite input) cannot be appended to its coloured array, with what to
   * do; empty when it can.
   */
  std::string SeparateOpacityProblem(vtkDataSet* input);

  /**
   * The superclass's, before each render. Nothing to draw (no array, an
   * unusable separate opacity array, or shaders this context cannot build):
   * the mapper is left out of the render and one message says why and what
   * to do.
   */
  void UpdateMapperParameters() override;

  /**
   * The mapper's errors and warnings reach ParaView's Output Messages through
   * Report(), with what to do about them in ParaView.
   */
  void OnMapperMessage(vtkObject* caller, unsigned long event, void* text);

  /**
   * Prints `message` as an error (else a warning) unless it was printed since
   * the last frame drawn without any message: each problem is reported once,
   * not once per frame, and again after it was solved and comes back.
   */
  void Report(bool error, const std::string& message);

  vtkPartialPreIntegrationMapper* Mapper;
  std::set<std::string> Reported;
  // the volume LOD (interactive frames of large meshes)
  bool VolumeLOD = true;
  int VolumeLODCells = 15000; // the XML default too
  vtkPartialPreIntegrationMapper* LODVolumeMapper;
  vtkSmartPointer<vtkDataObject> LODVolume; // the coarse mesh of the last REQUEST_UPDATE_LOD
  int MessagesSinceRender = 0;      // messages (printed or not) since the last render
  bool ShadersFailed = false;       // the mapper could not build its shaders here
  std::string SeparateOpacityError; // why the separate opacity array cannot be used

private:
  vtkPartialPreIntegrationRepresentation(const vtkPartialPreIntegrationRepresentation&) = delete;
  void operator=(const vtkPartialPreIntegrationRepresentation&) = delete;
};

#endif
