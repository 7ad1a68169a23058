/**
 * @file ppiVTKIsosurfaces.h
 * @brief The one conversion of a vtkVolumeProperty's isosurfaces and of a
 * renderer's lights into what the core draws (ppi::Isosurfaces), used by the
 * mapper and by the exact reference, so both draw the same surfaces.
 */
#ifndef ppiVTKIsosurfaces_h
#define ppiVTKIsosurfaces_h

#include "ppiIsosurface.h"
#include "ppiTransferFunction.h"

class vtkLightCollection;
class vtkMatrix4x4;
class vtkVolumeProperty;

namespace ppi
{
/**
 * The isosurfaces of property (GetIsoSurfaceValues()): the finite values
 * strictly inside dataRange (no cell can cross another), sorted, without
 * repeats, mapped by frame (the scalars' float frame); colour: the colour
 * function at the value (evaluated as the volume's, ppiVTKTransferFunction),
 * grey for a one-channel property; opacity: `opacity` if it is >= 0, else
 * the scalar opacity function at the value (clamped to [0, 1]). Shading is
 * the property's Shade and its ambient, diffuse, specular and specular power;
 * the lights are left empty (LightsFromCollection). Returns the number of
 * NaN values, which are ignored.
 */
int IsosurfacesFromProperty(vtkVolumeProperty* property, double opacity, const double dataRange[2],
  const ScalarFrame& frame, Isosurfaces& surfaces);

/**
 * The switched-on lights of `lights` as directional lights for ShadeSurface:
 * direction from the light's (transformed) position to its focal point,
 * mapped by the 3x3 part of toCoordinates (world to view for the mapper;
 * nullptr: world), colour = diffuse colour x intensity. A positional light is
 * taken as such a directional light (no attenuation, no cone). Returns the
 * number of positional lights.
 */
int LightsFromCollection(
  vtkLightCollection* lights, const vtkMatrix4x4* toCoordinates, std::vector<Light>& out);
}

#endif
