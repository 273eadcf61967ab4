// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearMarchCounters.h
 * @brief  Work counters of the cell walk and of the integration, per thread.
 *
 * Internal header of CurvilinearVolume::RayCast. Each thread counts into its own copy; the
 * frame sums them (vtkCurvilinearFrame.h), and the caster reports them in its statistics,
 * so that a change in where the work goes shows in one run.
 */
#ifndef vtkCurvilinearMarchCounters_h
#define vtkCurvilinearMarchCounters_h

namespace vtkCurvilinear
{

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

  void Add(const IntegrationCounters& other)
  {
    this->Pieces += other.Pieces;
    this->SubPieces += other.SubPieces;
    this->Evaluations += other.Evaluations;
    this->Shaded += other.Shaded;
  }
};

} // namespace vtkCurvilinear

#endif
