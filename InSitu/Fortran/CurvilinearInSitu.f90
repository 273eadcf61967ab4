! SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
! SPDX-License-Identifier: BSD-3-Clause
! Fortran binding of the in-situ API (iso_c_binding over CurvilinearInSitu.h).
!
! The four calls: cv_insitu_initialize, cv_insitu_set_grid + cv_insitu_set_field,
! cv_insitu_execute, cv_insitu_finalize. Each is a function returning CV_INSITU_OK (0) or
! an error code; cv_insitu_error_message() gives the message of the last failure.
!
! Arrays are wrapped, not copied: pass contiguous arrays that keep their address until
! cv_insitu_finalize (allocatable or module arrays with the TARGET attribute), never array
! sections or expressions, which the compiler may pass as temporary copies.
module curvilinear_insitu
  use, intrinsic :: iso_c_binding
  implicit none
  private

  integer, parameter, public :: CV_INSITU_OK = 0
  integer, parameter, public :: CV_INSITU_ERROR_NULL_POINTER = 1
  integer, parameter, public :: CV_INSITU_ERROR_SIZE = 2
  integer, parameter, public :: CV_INSITU_ERROR_ORDER = 3
  integer, parameter, public :: CV_INSITU_ERROR_ARGUMENT = 4
  integer, parameter, public :: CV_INSITU_ERROR_CATALYST = 5
  integer, parameter, public :: CV_INSITU_NOT_FOUND = 6
  integer, parameter, public :: CV_INSITU_POINTS = 0
  integer, parameter, public :: CV_INSITU_CELLS = 1

  public :: cv_insitu_initialize, cv_insitu_set_grid, cv_insitu_set_grid_interleaved
  public :: cv_insitu_set_field
  public :: cv_insitu_execute, cv_insitu_finalize, cv_insitu_get_parameter
  public :: cv_insitu_error_message

  interface
    integer(c_int) function c_initialize(script, comm, steering, context) &
        bind(c, name="cv_insitu_initialize_fortran")
      import :: c_int, c_char, c_ptr
      character(kind=c_char), intent(in) :: script(*), steering(*)
      integer(c_int), value :: comm
      type(c_ptr), intent(out) :: context
    end function

    integer(c_int) function c_set_grid(context, global_dimensions, offset, dimensions, &
        ghost_layers, x, y, z) bind(c, name="cv_insitu_set_grid")
      import :: c_int, c_ptr
      type(c_ptr), value :: context
      integer(c_int), intent(in) :: global_dimensions(3), offset(3), dimensions(3)
      integer(c_int), intent(in) :: ghost_layers(6)
      type(c_ptr), value :: x, y, z
    end function

    integer(c_int) function c_set_grid_interleaved(context, global_dimensions, offset, &
        dimensions, ghost_layers, xyz) bind(c, name="cv_insitu_set_grid_interleaved")
      import :: c_int, c_ptr
      type(c_ptr), value :: context
      integer(c_int), intent(in) :: global_dimensions(3), offset(3), dimensions(3)
      integer(c_int), intent(in) :: ghost_layers(6)
      type(c_ptr), value :: xyz
    end function

    integer(c_int) function c_set_field(context, name, association, values, count) &
        bind(c, name="cv_insitu_set_field")
      import :: c_int, c_char, c_ptr, c_long_long
      type(c_ptr), value :: context
      character(kind=c_char), intent(in) :: name(*)
      integer(c_int), value :: association
      type(c_ptr), value :: values
      integer(c_long_long), value :: count
    end function

    integer(c_int) function c_execute(context, step, time) bind(c, name="cv_insitu_execute")
      import :: c_int, c_ptr, c_long_long, c_double
      type(c_ptr), value :: context
      integer(c_long_long), value :: step
      real(c_double), value :: time
    end function

    integer(c_int) function c_finalize(context) bind(c, name="cv_insitu_finalize")
      import :: c_int, c_ptr
      type(c_ptr), intent(inout) :: context
    end function

    integer(c_int) function c_get_parameter(context, name, value) &
        bind(c, name="cv_insitu_get_parameter")
      import :: c_int, c_char, c_ptr, c_double
      type(c_ptr), value :: context
      character(kind=c_char), intent(in) :: name(*)
      real(c_double), intent(inout) :: value
    end function

    type(c_ptr) function c_last_error() bind(c, name="cv_insitu_last_error")
      import :: c_ptr
    end function

    integer(c_size_t) function c_strlen(text) bind(c, name="strlen")
      import :: c_size_t, c_ptr
      type(c_ptr), value :: text
    end function
  end interface

contains

  !> Starts Catalyst with one script on the communicator `comm` (a Fortran MPI handle);
  !> `steering` is the steering file ("" for none).
  integer function cv_insitu_initialize(script, comm, steering, context) result(status)
    character(len=*), intent(in) :: script, steering
    integer, intent(in) :: comm
    type(c_ptr), intent(out) :: context
    status = c_initialize(trim(script) // c_null_char, int(comm, c_int), &
      trim(steering) // c_null_char, context)
  end function

  !> This rank's block: global point dimensions, global index (0-based) of its first point,
  !> its point dimensions, ghost layers (lower/upper i, j, k) and coordinates (i fastest).
  integer function cv_insitu_set_grid(context, global_dimensions, offset, dimensions, &
      ghost_layers, x, y, z) result(status)
    type(c_ptr), intent(in) :: context
    integer, intent(in) :: global_dimensions(3), offset(3), dimensions(3), ghost_layers(6)
    real(c_double), intent(in), target :: x(*), y(*), z(*)
    status = c_set_grid(context, int(global_dimensions, c_int), int(offset, c_int), &
      int(dimensions, c_int), int(ghost_layers, c_int), c_loc(x), c_loc(y), c_loc(z))
  end function

  !> The same with interleaved coordinates, xyz(3, ni, nj, nk): faster to render.
  integer function cv_insitu_set_grid_interleaved(context, global_dimensions, offset, &
      dimensions, ghost_layers, xyz) result(status)
    type(c_ptr), intent(in) :: context
    integer, intent(in) :: global_dimensions(3), offset(3), dimensions(3), ghost_layers(6)
    real(c_double), intent(in), target :: xyz(*)
    status = c_set_grid_interleaved(context, int(global_dimensions, c_int), int(offset, c_int), &
      int(dimensions, c_int), int(ghost_layers, c_int), c_loc(xyz))
  end function

  !> A named field of the block: `count` values per point or per cell (ghosts included).
  integer function cv_insitu_set_field(context, name, association, values, count) result(status)
    type(c_ptr), intent(in) :: context
    character(len=*), intent(in) :: name
    integer, intent(in) :: association
    real(c_double), intent(in), target :: values(*)
    integer(c_long_long), intent(in) :: count
    status = c_set_field(context, trim(name) // c_null_char, int(association, c_int), &
      c_loc(values), count)
  end function

  !> One time step: steering, then the Catalyst pipelines if they want this step.
  integer function cv_insitu_execute(context, step, time) result(status)
    type(c_ptr), intent(in) :: context
    integer, intent(in) :: step
    real(c_double), intent(in) :: time
    status = c_execute(context, int(step, c_long_long), time)
  end function

  !> Ends Catalyst; `context` becomes c_null_ptr.
  integer function cv_insitu_finalize(context) result(status)
    type(c_ptr), intent(inout) :: context
    status = c_finalize(context)
  end function

  !> The first value of a steering entry; CV_INSITU_NOT_FOUND leaves `value` as it is.
  integer function cv_insitu_get_parameter(context, name, value) result(status)
    type(c_ptr), intent(in) :: context
    character(len=*), intent(in) :: name
    real(c_double), intent(inout) :: value
    status = c_get_parameter(context, trim(name) // c_null_char, value)
  end function

  !> The message of the last failed call.
  function cv_insitu_error_message() result(message)
    character(len=:), allocatable :: message
    character(kind=c_char), pointer :: text(:)
    type(c_ptr) :: pointer
    integer :: n, length
    pointer = c_last_error()
    length = int(c_strlen(pointer))
    call c_f_pointer(pointer, text, [length])
    allocate(character(len=length) :: message)
    do n = 1, length
      message(n:n) = text(n)
    end do
  end function

end module curvilinear_insitu
