// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearMarchCounters.h
 * @brief  Work counters of the cell walk and of the integration, and stage times, per thread.
 *
 * Internal header of CurvilinearVolume::RayCast. Each thread counts into its own copy; the
 * frame sums them (vtkCurvilinearFrame.h), and the caster reports them in its statistics,
 * so that a change in where the work goes shows in one run.
 */
#ifndef vtkCurvilinearMarchCounters_h
#define vtkCurvilinearMarchCounters_h

#include <algorithm>
#include <chrono>
#include <cmath>

namespace vtkCurvilinear
{

/// What a ray's time is spent on (vtkCurvilinearRayCaster::Statistics::StageSeconds).
enum class Stage
{
  Rays,        // the camera ray, the grid's boundary and bricks, compositing the pixel
  FirstSample, // locating the cell where a walk starts or resumes
  Walk,        // from cell to cell through the faces
  Colour,      // integrating the pieces: scalar, transfer functions, compositing
  Shading,     // gradients and lighting
  FixedSteps,  // rays sampled at fixed steps (other locators, rays near folded cells)
  Count
};
constexpr int StageCount = static_cast<int>(Stage::Count);

/**
 * Times the stages of the rays it samples. Reading the clock at every change of stage of
 * every ray would cost about a tenth of a frame, so only every SampledRayPeriod-th ray is
 * timed (a fixed pattern of pixels, the same whatever the threads) and the frame's stage
 * times are those of the timed rays scaled by rays / timed rays. A reading of the clock
 * (ReadingSeconds) is taken off the stage it ends, or the stages of many short steps, the
 * walk and the colour, would seem a fifth longer than they are. The image never depends
 * on it.
 */
class StageClock
{
public:
  static constexpr int SampledRayPeriod = 16;

  /// Whether pixel (i, j)'s ray is timed: one pixel in 16 of each row, shifted row by row.
  static bool Sampled(int i, int j) { return ((i + 5 * j) % SampledRayPeriod) == 0; }

  /// Starts a ray (in the Rays stage), timed if `sampled`.
  void StartRay(bool sampled)
  {
    this->Timing = sampled;
    if (sampled)
    {
      ++this->TimedRays;
      this->Current = Stage::Rays;
      this->Last = Clock::now();
    }
  }

  /// Ends the current stage of a timed ray and starts `stage`; does nothing on other rays.
  void Switch(Stage stage)
  {
    if (!this->Timing)
    {
      return;
    }
    const Clock::time_point now = Clock::now();
    this->Seconds[static_cast<int>(this->Current)] +=
      std::chrono::duration<double>(now - this->Last).count() - ReadingSeconds();
    this->Last = now;
    this->Current = stage;
  }

  /// The stage the current ray is in (to return to after a nested stage).
  Stage Now() const { return this->Current; }

  /// Ends the ray's timing.
  void EndRay()
  {
    this->Switch(Stage::Rays);
    this->Timing = false;
  }

  void Add(const StageClock& other)
  {
    for (int k = 0; k < StageCount; ++k)
    {
      this->Seconds[k] += other.Seconds[k];
    }
    this->TimedRays += other.TimedRays;
  }

  double Seconds[StageCount] = {}; // of the timed rays, per stage
  long long TimedRays = 0;

private:
  using Clock = std::chrono::steady_clock;

  /// What one reading of the clock costs, measured once per process (the least of a few
  /// batches, so that a batch the thread was preempted in does not count).
  static double ReadingSeconds()
  {
    static const double seconds = []()
    {
      constexpr int batches = 8, readings = 512;
      double least = HUGE_VAL;
      for (int b = 0; b < batches; ++b)
      {
        const Clock::time_point start = Clock::now();
        Clock::time_point last = start;
        for (int n = 0; n < readings; ++n)
        {
          last = Clock::now();
        }
        least = std::min(least, std::chrono::duration<double>(last - start).count() / readings);
      }
      return least;
    }();
    return seconds;
  }

  bool Timing = false;
  Stage Current = Stage::Rays;
  Clock::time_point Last;
};

/// Work of the cell walk (vtkCurvilinearCellWalk.h).
struct WalkCounters
{
  long long Cells = 0;        // cells entered
  long long FaceTests = 0;    // ray/patch tests
  long long AllFaceTests = 0; // exits for which every face was tested

  void Add(const WalkCounters& other)
  {
    this->Cells += other.Cells;
    this->FaceTests += other.FaceTests;
    this->AllFaceTests += other.AllFaceTests;
  }
};

/// Work of the integration (vtkCurvilinearPieceIntegrator.h).
struct IntegrationCounters
{
  long long Pieces = 0;      // pieces of ray in a cell integrated
  long long SubPieces = 0;   // linear sub-pieces composited
  long long Evaluations = 0; // scalar evaluations inside pieces
  long long Shaded = 0;      // shading evaluations
  long long Unlocated = 0;   // positions inside pieces not found (the scalar taken linear)

  void Add(const IntegrationCounters& other)
  {
    this->Pieces += other.Pieces;
    this->SubPieces += other.SubPieces;
    this->Evaluations += other.Evaluations;
    this->Shaded += other.Shaded;
    this->Unlocated += other.Unlocated;
  }
};

} // namespace vtkCurvilinear

#endif
