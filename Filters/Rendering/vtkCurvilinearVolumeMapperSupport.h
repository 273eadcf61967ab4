// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearVolumeMapperSupport.h
 * @brief  The steps of vtkCurvilinearVolumeMapper::Render that need no mapper state.
 *
 * Private to CurvilinearVolume::Rendering. Each function translates one thing between
 * VTK's rendering and the caster's conventions (matrices, the scalar array, lights, the
 * depth buffer, the display helper's texture), so that Render() reads as the sequence of
 * steps of a frame. None makes OpenGL calls.
 */
#ifndef vtkCurvilinearVolumeMapperSupport_h
#define vtkCurvilinearVolumeMapperSupport_h

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkCamera;
class vtkDataObject;
class vtkLight;
class vtkLightCollection;
class vtkStructuredGrid;

namespace vtkCurvilinearVolumeMapperSupport
{
/// Row-major 4x4 product c = a b.
void Multiply(const double a[16], const double b[16], double c[16]);

/// Applies a row-major 4x4 matrix to (x, y, z, w).
void Apply(const double m[16], const double in[4], double out[4]);

/**
 * If the affine matrix m is a similarity (rotation, uniform scale, translation; no
 * reflection, no projective row), returns true with its scale factor.
 */
bool IsSimilarity(const double m[16], double& scale);

void Normalize3(double v[3]);

/// The first structured grid with points in a grid or a composite dataset (null if none).
vtkStructuredGrid* FirstGrid(vtkDataObject* input);

/// A grid or composite dataset with every structured grid in it mapped by m (arrays shared).
vtkSmartPointer<vtkDataObject> TransformedCopy(vtkDataObject* input, const double m[16]);

/// How the mapper was told to select its array (vtkAbstractMapper's settings).
struct ArraySelection
{
  int ScalarMode;
  int ArrayAccessMode;
  int ArrayId;
  const char* ArrayName;
};

/**
 * Selects the array on `grid` as VTK's volume mappers do and gives the name to hand the
 * caster (empty: the active scalars) and whether it is cell data. Returns why nothing can
 * be rendered, or an empty string.
 */
std::string SelectArray(
  vtkStructuredGrid* grid, const ArraySelection& selection, std::string& arrayName, bool& cells);

/**
 * Copies the renderer's lights into `copies` (kept between frames), in grid coordinates:
 * scene lights through worldToGrid, headlights at the grid camera.
 */
void CopyLights(vtkLightCollection* lights, const double worldToGrid[16], vtkCamera* gridCamera,
  vtkLightCollection* copies, std::vector<vtkSmartPointer<vtkLight>>& lightCopies);

/**
 * Where each of the nx x ny rays must stop, in grid units (world distance / scale): the
 * depth buffer (width x height values in [0, 1]; null: the far plane everywhere) unprojected
 * through the camera, as the distance from the eye (perspective) or from the image plane
 * (parallel).
 */
void RayEndsFromDepth(const float* depth, int width, int height, int nx, int ny, vtkCamera* camera,
  double aspect, double scale, std::vector<float>& ends);

/**
 * Fills the display helper's texture (16-bit premultiplied RGBA, power-of-two rows, size
 * memorySize, reallocated when it changes) with the nx x ny image of rays: the rays in the
 * odd texels of a (2 nx + 1) x (2 ny + 1) texture, the even texels between them the mean of
 * their neighbours. The helper stretches a texture so that the centres of its first and
 * last texels fall on the viewport edges, texel n of N at normalised position
 * -1 + 2n/(N-1), so odd texel 2i+1 lies exactly at ray i's position -1 + (2i+1)/n: at full
 * resolution every screen pixel centre falls on a texel centre and shows its own ray
 * unchanged (a texture of n texels could not be placed that way); at reduced resolution
 * the screen shows the bilinear interpolation of the rays.
 */
void FillTexture(
  const float* rgba, int nx, int ny, std::vector<unsigned short>& texture, int memorySize[2]);
} // namespace vtkCurvilinearVolumeMapperSupport

#endif
// VTK-HeaderTest-Exclude: vtkCurvilinearVolumeMapperSupport.h
