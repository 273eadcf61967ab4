! SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
! SPDX-License-Identifier: BSD-3-Clause
! cvplume_fortran: a short Fortran driver of the in-situ API (module curvilinear_insitu).
! A puff of pollutant drifts east over a hill on a terrain-following grid, split over the
! MPI ranks in slabs along x with one ghost plane towards each neighbour; the field is
! analytic (no solver), the point is the four calls.
!
! usage: cvplume_fortran SCRIPT [STEPS]   (environment as for cvplume's default script)
program cvplume_fortran
  use mpi
  use curvilinear_insitu
  use, intrinsic :: iso_c_binding
  implicit none
  integer, parameter :: ni = 41, nj = 31, nk = 21
  real(c_double), parameter :: length = 6600d0, width = 4600d0, top = 2000d0, wind = 8d0
  real(c_double), allocatable, target :: x(:, :, :), y(:, :, :), z(:, :, :), conc(:, :, :)
  type(c_ptr) :: insitu
  character(len=512) :: script, argument
  integer :: ierr, rank, ranks, first, last, lo, hi, i, j, k, step, steps, status
  integer :: global(3), offset(3), dims(3), ghosts(6)
  real(c_double) :: ground, sigma, time, px, rate

  call MPI_Init(ierr)
  call MPI_Comm_rank(MPI_COMM_WORLD, rank, ierr)
  call MPI_Comm_size(MPI_COMM_WORLD, ranks, ierr)
  call get_command_argument(1, script)
  steps = 40
  if (command_argument_count() >= 2) then
    call get_command_argument(2, argument)
    read (argument, *) steps
  end if

  ! This rank's slab (0-based global indices), with ghost planes where a neighbour is.
  first = rank * ni / ranks
  last = (rank + 1) * ni / ranks - 1
  ghosts = 0
  if (rank > 0) ghosts(1) = 1
  if (rank < ranks - 1) ghosts(2) = 1
  lo = first - ghosts(1)
  hi = last + ghosts(2)
  global = [ni, nj, nk]
  offset = [lo, 0, 0]
  dims = [hi - lo + 1, nj, nk]
  allocate(x(lo:hi, nj, nk), y(lo:hi, nj, nk), z(lo:hi, nj, nk), conc(lo:hi, nj, nk))
  do k = 1, nk
    sigma = (exp(2.5d0 * (k - 1) / (nk - 1)) - 1d0) / (exp(2.5d0) - 1d0)
    do j = 1, nj
      do i = lo, hi
        x(i, j, k) = length * i / (ni - 1)
        y(i, j, k) = width * (j - 1) / (nj - 1)
        ground = 60d0 + 400d0 * exp(-((x(i, j, k) / length - 0.5d0)**2 + &
          (y(i, j, k) / width - 0.5d0)**2) / 0.02d0)
        z(i, j, k) = ground + (top - ground) * sigma
      end do
    end do
  end do
  conc(:, :, :) = 0d0

  ! 1. initialise, 2. hand over the grid and the field.
  status = cv_insitu_initialize(script, MPI_COMM_WORLD, "", insitu)
  if (status == CV_INSITU_OK) status = cv_insitu_set_grid(insitu, global, offset, dims, &
    ghosts, x, y, z)
  if (status == CV_INSITU_OK) status = cv_insitu_set_field(insitu, "conc", CV_INSITU_POINTS, &
    conc, int(size(conc), c_long_long))
  if (status /= CV_INSITU_OK) then
    print '(a, i0, 2a)', 'cvplume_fortran: in situ failed (', status, '): ', cv_insitu_error_message()
    call MPI_Abort(MPI_COMM_WORLD, 1, ierr)
  end if

  time = 0d0
  rate = 1d0
  do step = 1, steps
    time = time + 10d0
    px = 800d0 + wind * time
    ! The puff follows the terrain 300 m above the ground. (conc(:, :, k) = ..., never
    ! conc = ...: assignment to a whole allocatable array may reallocate it, and the
    ! in-situ library would keep reading the old memory.)
    do k = 1, nk
      conc(:, :, k) = rate * exp(-((x(:, :, k) - px)**2 + (y(:, :, k) - 0.5d0 * width)**2) &
        / (2d0 * 500d0**2) - (z(:, :, k) - z(:, :, 1) - 300d0)**2 / (2d0 * 200d0**2))
    end do
    ! 3. execute (steering: the entry emission_rate, when a steering file is given).
    status = cv_insitu_execute(insitu, step, time)
    if (status /= CV_INSITU_OK .and. rank == 0) print '(2a)', 'cvplume_fortran: ', &
      cv_insitu_error_message()
    status = cv_insitu_get_parameter(insitu, "emission_rate", rate)
  end do

  ! 4. finalise.
  status = cv_insitu_finalize(insitu)
  if (rank == 0) print '(a, i0, a, f8.1, a)', 'cvplume_fortran summary: steps ', steps, &
    ', simulated time ', time, ' s'
  call MPI_Finalize(ierr)
end program cvplume_fortran
