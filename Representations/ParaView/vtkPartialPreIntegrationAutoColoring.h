/**
 * @class   vtkPartialPreIntegrationAutoColoring
 * @brief   Switching a display to "Partial Pre-Integration" picks an array to
 *          render, as ParaView does when it is switched to "Volume".
 *
 * ParaView 5.11's vtkSMPVRepresentationProxy::SetRepresentationType colours
 * an uncoloured display by an array (its first point array, else its first
 * cell array) and rescales the colour map and the opacity function to that
 * array's range, but only for the types it knows by name ("Volume", "Slice",
 * "NVIDIA IndeX"). Install() gives "Partial Pre-Integration" the same rule:
 * it watches the representation proxies of every session and, when a proxy's
 * Representation becomes "Partial Pre-Integration" while it is not coloured
 * by an array, does what SetRepresentationType does for "Volume". Displays
 * restored from a state file are left as the file has them.
 *
 * The plugin calls Install() when it loads (paraview_add_plugin INITIALIZERS,
 * Plugin/CMakeLists.txt), in every process that loads it; it does nothing in
 * a process without ParaView's client-side proxy manager (a pvserver).
 * docs/paraview.md says why this mechanism and not another.
 *
 * Not wrapped: ParaView calls it through the plugin, tests see its effect.
 */
#ifndef vtkPartialPreIntegrationAutoColoring_h
#define vtkPartialPreIntegrationAutoColoring_h

#include "vtkPartialPreIntegrationParaViewModule.h" // for export macro

class vtkSMProxy;

class VTKPARTIALPREINTEGRATIONPARAVIEW_EXPORT vtkPartialPreIntegrationAutoColoring
{
public:
  /// The representation type's name in the Representation list.
  static const char* GetRepresentationType() { return "Partial Pre-Integration"; }

  /// Starts watching (once per process; later calls do nothing).
  static void Install();

  /**
   * ParaView's rule for "Volume": if `representation` (a
   * vtkSMPVRepresentationProxy) is not coloured by an array, colour it by its
   * first point array (else its first array) and rescale the transfer
   * functions to that array's range. Returns whether it coloured it.
   */
  static bool ColorByFirstArray(vtkSMProxy* representation);
};

#endif
