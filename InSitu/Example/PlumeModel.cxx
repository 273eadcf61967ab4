// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// The example's advection-diffusion solver (see PlumeModel.h). No VTK here.
#include "PlumeModel.h"

#include <algorithm>
#include <cmath>

namespace
{
constexpr double Pi = 3.14159265358979323846;
/// Stack position (fractions of the domain), height above ground and source size (m).
constexpr double StackX = 0.12, StackY = 0.45, StackHeight = 200.0;
constexpr double SourceRadius = 150.0, SourceDepth = 80.0;
/// Source scale: about 1 just downwind of the stack at the default wind and rate.
constexpr double SourceScale = 0.014;
}

//------------------------------------------------------------------------------
PlumeModel::PlumeModel(const PlumeSettings& settings, MPI_Comm comm)
  : Settings(settings)
  , Comm(comm)
{
  MPI_Comm_rank(comm, &this->Rank);
  MPI_Comm_size(comm, &this->Ranks);
  const int* global = this->Settings.Dimensions;
  // Slabs along i: rank r owns points first..last, plus one ghost plane on each side that
  // has a neighbour.
  const int first = static_cast<int>(static_cast<long long>(this->Rank) * global[0] / this->Ranks);
  const int last =
    static_cast<int>(static_cast<long long>(this->Rank + 1) * global[0] / this->Ranks) - 1;
  this->Ghosts[0] = this->Rank > 0 ? 1 : 0;
  this->Ghosts[1] = this->Rank < this->Ranks - 1 ? 1 : 0;
  this->Offset_[0] = first - this->Ghosts[0];
  this->Local[0] = last + this->Ghosts[1] - this->Offset_[0] + 1;
  this->Local[1] = global[1];
  this->Local[2] = global[2];

  this->Dx = this->Settings.Length / (global[0] - 1);
  this->Dy = this->Settings.Width / (global[1] - 1);
  const long long count = static_cast<long long>(this->Local[0]) * this->Local[1] * this->Local[2];
  for (auto* array : { &this->XCoordinates, &this->YCoordinates, &this->ZCoordinates, &this->Height,
         &this->Source, &this->Concentration, &this->Next })
  {
    array->assign(static_cast<std::size_t>(count), 0.0);
  }
  this->Interleaved.assign(static_cast<std::size_t>(3 * count), 0.0);
  const double beta = this->Settings.Stretching;
  const double stackX = StackX * this->Settings.Length, stackY = StackY * this->Settings.Width;
  for (int k = 0; k < this->Local[2]; ++k)
  {
    const double sigma = static_cast<double>(k) / (global[2] - 1);
    const double layer = beta > 0.0 ? std::expm1(beta * sigma) / std::expm1(beta) : sigma;
    for (int j = 0; j < this->Local[1]; ++j)
    {
      for (int i = 0; i < this->Local[0]; ++i)
      {
        const long long id = this->Id(i, j, k);
        const double x = (this->Offset_[0] + i) * this->Dx, y = j * this->Dy;
        const double ground = this->TerrainHeight(x, y);
        const double z = ground + (this->Settings.Top - ground) * layer;
        this->XCoordinates[id] = x;
        this->YCoordinates[id] = y;
        this->ZCoordinates[id] = z;
        this->Interleaved[3 * id] = x;
        this->Interleaved[3 * id + 1] = y;
        this->Interleaved[3 * id + 2] = z;
        this->Height[id] = z - ground;
        const double r2 = (x - stackX) * (x - stackX) + (y - stackY) * (y - stackY);
        const double h = (z - ground - StackHeight) / SourceDepth;
        this->Source[id] =
          SourceScale * std::exp(-r2 / (2.0 * SourceRadius * SourceRadius) - 0.5 * h * h);
      }
    }
  }
  // The largest diagonal coefficient of the diffusion operator bounds the time step.
  double largest = 0.0;
  const double kh = this->Settings.HorizontalDiffusivity, kz = this->Settings.VerticalDiffusivity;
  for (int k = 0; k < this->Local[2]; ++k)
  {
    for (int j = 0; j < this->Local[1]; ++j)
    {
      for (int i = 0; i < this->Local[0]; ++i)
      {
        const long long id = this->Id(i, j, k);
        const double below =
          k > 0 ? this->ZCoordinates[id] - this->ZCoordinates[this->Id(i, j, k - 1)] : 0.0;
        const double above = k + 1 < this->Local[2]
          ? this->ZCoordinates[this->Id(i, j, k + 1)] - this->ZCoordinates[id]
          : 0.0;
        const double width = 0.5 * (below + above);
        const double vertical =
          kz * ((below > 0.0 ? 1.0 / below : 0.0) + (above > 0.0 ? 1.0 / above : 0.0)) / width;
        largest = std::max(
          largest, 2.0 * kh / (this->Dx * this->Dx) + 2.0 * kh / (this->Dy * this->Dy) + vertical);
      }
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, &largest, 1, MPI_DOUBLE, MPI_MAX, comm);
  this->DiffusionStep = largest;
}

//------------------------------------------------------------------------------
double PlumeModel::TerrainHeight(double x, double y) const
{
  // A valley with two hills in the plume's path and a ridge along the north side.
  const double u = x / this->Settings.Length, v = y / this->Settings.Width;
  auto bump = [](double du, double dv, double radius)
  { return std::exp(-(du * du + dv * dv) / (radius * radius)); };
  return 50.0 + 380.0 * bump(u - 0.45, v - 0.50, 0.14) + 260.0 * bump(u - 0.74, v - 0.36, 0.10) +
    300.0 * std::exp(-std::pow((v - 0.9) / 0.1, 2.0)) * (0.7 + 0.3 * std::cos(2.0 * Pi * 2.0 * u)) +
    25.0 * std::sin(2.0 * Pi * 2.5 * u) * std::sin(2.0 * Pi * 1.5 * v);
}

//------------------------------------------------------------------------------
void PlumeModel::SetWindSpeed(double speed)
{
  this->Settings.WindSpeed = std::max(0.0, speed);
}

//------------------------------------------------------------------------------
double PlumeModel::WindAt(long long id) const
{
  // Logarithmic profile up to the grid's top, along the terrain-following layers.
  return this->Settings.WindSpeed * std::log1p(this->Height[id] / 2.0) /
    std::log1p(this->Settings.Top / 2.0);
}

//------------------------------------------------------------------------------
double PlumeModel::Step()
{
  const int* global = this->Settings.Dimensions;
  const double speed = this->Settings.WindSpeed;
  // The north wind component meanders with x; both are at most their top values.
  const double dt = 0.9 / (this->DiffusionStep + speed / this->Dx + 0.15 * speed / this->Dy);
  const double kh = this->Settings.HorizontalDiffusivity, kz = this->Settings.VerticalDiffusivity;
  const double rate = this->Settings.EmissionRate;
  const std::vector<double>& c = this->Concentration;
  const std::vector<double>& z = this->ZCoordinates;
  for (int k = 0; k < this->Local[2]; ++k)
  {
    for (int j = 0; j < this->Local[1]; ++j)
    {
      for (int i = this->Ghosts[0]; i < this->Local[0] - this->Ghosts[1]; ++i)
      {
        const long long id = this->Id(i, j, k);
        const int gi = this->Offset_[0] + i;
        if (gi == 0)
        {
          this->Next[id] = 0.0; // clean air comes in from the west
          continue;
        }
        const double west = c[this->Id(i - 1, j, k)];
        const double east = gi + 1 < global[0] ? c[this->Id(i + 1, j, k)] : c[id];
        const double south = j > 0 ? c[this->Id(i, j - 1, k)] : c[id];
        const double north = j + 1 < this->Local[1] ? c[this->Id(i, j + 1, k)] : c[id];
        const double u = this->WindAt(id);
        const double v =
          0.15 * u * std::sin(2.0 * Pi * this->XCoordinates[id] / this->Settings.Length);
        const double advection = (u >= 0.0 ? u * (c[id] - west) : u * (east - c[id])) / this->Dx +
          (v >= 0.0 ? v * (c[id] - south) : v * (north - c[id])) / this->Dy;
        const double horizontal = kh *
          ((east - 2.0 * c[id] + west) / (this->Dx * this->Dx) +
            (north - 2.0 * c[id] + south) / (this->Dy * this->Dy));
        double up = 0.0, down = 0.0, below = 0.0, above = 0.0;
        if (k + 1 < this->Local[2])
        {
          const long long top = this->Id(i, j, k + 1);
          above = z[top] - z[id];
          up = kz * (c[top] - c[id]) / above;
        }
        if (k > 0)
        {
          const long long bottom = this->Id(i, j, k - 1);
          below = z[id] - z[bottom];
          down = kz * (c[id] - c[bottom]) / below;
        }
        const double vertical = (up - down) / (0.5 * (above + below));
        this->Next[id] = c[id] + dt * (horizontal + vertical - advection + rate * this->Source[id]);
      }
    }
  }
  this->Concentration.swap(this->Next);
  this->ExchangeGhosts();
  return dt;
}

//------------------------------------------------------------------------------
void PlumeModel::ExchangeGhosts()
{
  const int plane = this->Local[1] * this->Local[2];
  std::vector<double> send(static_cast<std::size_t>(plane)), receive(send.size());
  auto pack = [&](int i)
  {
    for (int k = 0, n = 0; k < this->Local[2]; ++k)
      for (int j = 0; j < this->Local[1]; ++j, ++n)
        send[n] = this->Concentration[this->Id(i, j, k)];
  };
  auto unpack = [&](int i)
  {
    for (int k = 0, n = 0; k < this->Local[2]; ++k)
      for (int j = 0; j < this->Local[1]; ++j, ++n)
        this->Concentration[this->Id(i, j, k)] = receive[n];
  };
  const int west = this->Rank > 0 ? this->Rank - 1 : MPI_PROC_NULL;
  const int east = this->Rank < this->Ranks - 1 ? this->Rank + 1 : MPI_PROC_NULL;
  // Eastward: my last owned plane becomes the east neighbour's west ghost.
  pack(this->Local[0] - 1 - this->Ghosts[1]);
  MPI_Sendrecv(send.data(), plane, MPI_DOUBLE, east, 1, receive.data(), plane, MPI_DOUBLE, west, 1,
    this->Comm, MPI_STATUS_IGNORE);
  if (west != MPI_PROC_NULL)
  {
    unpack(0);
  }
  // Westward: my first owned plane becomes the west neighbour's east ghost.
  pack(this->Ghosts[0]);
  MPI_Sendrecv(send.data(), plane, MPI_DOUBLE, west, 2, receive.data(), plane, MPI_DOUBLE, east, 2,
    this->Comm, MPI_STATUS_IGNORE);
  if (east != MPI_PROC_NULL)
  {
    unpack(this->Local[0] - 1);
  }
}

//------------------------------------------------------------------------------
double PlumeModel::GlobalMaximum() const
{
  double largest = 0.0;
  for (double value : this->Concentration)
  {
    largest = std::max(largest, value);
  }
  MPI_Allreduce(MPI_IN_PLACE, &largest, 1, MPI_DOUBLE, MPI_MAX, this->Comm);
  return largest;
}
