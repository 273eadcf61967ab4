// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearFrame.h
 * @brief  Renders one frame of one or more blocks: tiles in parallel, stretches in order.
 *
 * Internal header of CurvilinearVolume::RayCast. For each pixel the frame renderer asks
 * every block where the pixel's ray is inside it (vtkCurvilinearBlockTracer.h), sorts all
 * the stretches by depth, so that blocks interleaving along a ray (A, then B, then A
 * again) are composited in their true order, and has each block sample its stretches.
 * Blocks that share a face meet at one depth and are each sampled up to it, never twice.
 *
 * The result is either the composited image, or, for compositing with other processes
 * that hold other blocks, one fragment per stretch: its depth range and its own
 * composited colour and opacity (for maximum or minimum intensity, its extreme value).
 * Fragments of all processes sorted by depth and composited give the image a single
 * process would.
 *
 * Tiles are rendered in parallel with vtkSMPTools, each thread with its own scratch and
 * counters; a pixel depends on its own ray only, so results do not depend on the number
 * of threads.
 */
#ifndef vtkCurvilinearFrame_h
#define vtkCurvilinearFrame_h

#include "vtkCurvilinearBlockTracer.h"

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

namespace vtkCurvilinear
{

/// One stretch of one ray in one block, composited alone.
struct Fragment
{
  double T0, T1;
  /// Premultiplied RGBA; for maximum/minimum intensity: extreme value, 0, 0, 1 if found.
  double Value[4];
};

/// Fragments of every pixel: pixel p's are Fragments[Offsets[p] .. Offsets[p+1]).
struct FragmentImage
{
  std::vector<long long> Offsets;
  std::vector<Fragment> Fragments;
};

struct FrameSettings
{
  RayCamera Camera; // directions of the rays (any block's camera)
  double NearPlaneDistance = 0.0;
  const float* RayEnd = nullptr; // per pixel, or null
  const TransferFunction* Transfer = nullptr;
  BlendMode Blend = vtkCurvilinearRayCaster::COMPOSITE_BLEND;
  const std::atomic<bool>* Abort = nullptr; // set from any thread to stop the frame, or null
  float* ErrorImage = nullptr;              // per pixel, the estimated error of its RGBA, or null
};

/// Summed work counters of a frame.
struct FrameCounters
{
  MarchCounters March;
  long long Rays = 0;
  long long RaysTerminatedEarly = 0;
  long long BoundaryTests = 0;
  double EstimateSquares = 0.0; // of every pixel's and channel's estimated error
  double EstimateMaximum = 0.0;

  void Add(const FrameCounters& other);
};

/**
 * Renders blocks (already binned) into image (width * height RGBA, bottom row first) or,
 * when fragments is not null, into fragments. The image is rendered in about twenty
 * bands of tiles; after each, progress(fraction done) is called on the calling thread,
 * and the frame stops (returning completed = false) when it returns false. Setting
 * settings.Abort stops it sooner: every pixel, and every few hundred samples of a ray,
 * reads the flag, so a frame of a few slow rays stops too (completed = false).
 */
FrameCounters RenderFrame(const std::vector<const BlockTracer*>& blocks,
  const FrameSettings& settings, float* image, FragmentImage* fragments,
  const std::function<bool(double)>& progress, bool& completed);

/**
 * Composites the fragments of several processes (or block groups) into image: per pixel,
 * all fragments sorted by depth, composited front to back (or the extreme value mapped
 * through the transfer functions).
 */
void CompositeFragments(const std::vector<const FragmentImage*>& parts, int pixels,
  const TransferFunction& transfer, BlendMode blend, float* image);

} // namespace vtkCurvilinear

#endif
