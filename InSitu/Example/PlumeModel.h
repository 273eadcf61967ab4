// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// The example simulation's physics: a pollutant emitted from a stack, carried by the wind
// and diffusing over hilly terrain, on a terrain-following grid split over MPI ranks in
// slabs along x (east). Plain C++ and MPI: it knows nothing of VTK or Catalyst, only the
// arrays it owns, which is what the in-situ API is for.
//
// Numerics (explicit, first order, deliberately simple): the wind blows along the grid's
// terrain-following layers, so advection is upwind along i and j only; diffusion is
// horizontal along the layers and vertical across them with the layers' real thickness;
// the ground and the top are closed, the west boundary brings clean air in, the others
// let the plume out. Each rank updates the points it owns and exchanges one ghost plane
// with each neighbour per step, so any number of ranks computes the same numbers.
#ifndef PlumeModel_h
#define PlumeModel_h

#include <mpi.h>

#include <vector>

/// Size of the domain and physical constants of the example.
struct PlumeSettings
{
  int Dimensions[3] = { 67, 47, 37 };  ///< grid points east, north, up
  double Length = 6600.0;              ///< domain east-west (m)
  double Width = 4600.0;               ///< domain north-south (m)
  double Top = 2000.0;                 ///< height of the grid's top (m)
  double Stretching = 2.5;             ///< layers crowd towards the ground
  double WindSpeed = 8.0;              ///< wind at the top of the boundary layer (m/s)
  double EmissionRate = 1.0;           ///< stack source strength (relative)
  double HorizontalDiffusivity = 30.0; ///< m^2/s
  double VerticalDiffusivity = 5.0;    ///< m^2/s
};

class PlumeModel
{
public:
  PlumeModel(const PlumeSettings& settings, MPI_Comm comm);

  /// Advances by one stable time step (from the current wind); returns its length (s).
  double Step();

  ///@{
  /// Steerable parameters, used from the next step on.
  void SetWindSpeed(double speed);
  void SetEmissionRate(double rate) { this->Settings.EmissionRate = rate; }
  double GetWindSpeed() const { return this->Settings.WindSpeed; }
  double GetEmissionRate() const { return this->Settings.EmissionRate; }
  ///@}

  ///@{
  /// This rank's block in the global point index space, ghost planes included.
  const int* GlobalDimensions() const { return this->Settings.Dimensions; }
  const int* Offset() const { return this->Offset_; }
  const int* Dimensions() const { return this->Local; }
  const int* GhostLayers() const { return this->Ghosts; }
  long long NumberOfPoints() const { return static_cast<long long>(this->Concentration.size()); }
  ///@}

  ///@{
  /// The block's arrays (i fastest), updated in place every step.
  const double* X() const { return this->XCoordinates.data(); }
  const double* Y() const { return this->YCoordinates.data(); }
  const double* Z() const { return this->ZCoordinates.data(); }
  /// The same coordinates interleaved (x y z per point), the layout that renders faster;
  /// the example keeps both to show both hand-over calls.
  const double* XYZ() const { return this->Interleaved.data(); }
  const double* GetConcentration() const { return this->Concentration.data(); }
  ///@}

  /// Largest concentration over all ranks (collective).
  double GlobalMaximum() const;

private:
  double TerrainHeight(double x, double y) const;
  double WindAt(long long id) const;
  void ExchangeGhosts();
  long long Id(int i, int j, int k) const
  {
    return (static_cast<long long>(k) * this->Local[1] + j) * this->Local[0] + i;
  }

  PlumeSettings Settings;
  MPI_Comm Comm;
  int Rank = 0, Ranks = 1;
  int Offset_[3] = { 0, 0, 0 };
  int Local[3] = { 0, 0, 0 };
  int Ghosts[6] = { 0, 0, 0, 0, 0, 0 };
  double Dx = 0.0, Dy = 0.0;
  double DiffusionStep = 0.0; ///< stable step of the diffusion terms (global)
  std::vector<double> XCoordinates, YCoordinates, ZCoordinates;
  std::vector<double> Interleaved;
  std::vector<double> Height; ///< height above ground of each point
  std::vector<double> Source; ///< emission pattern (per unit rate)
  std::vector<double> Concentration, Next;
};

#endif
