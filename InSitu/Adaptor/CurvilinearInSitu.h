// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/*
 * Curvilinear Volume in situ: the C API a simulation calls, in four steps.
 *
 *   1. cv_insitu_initialize   Catalyst scripts, MPI communicator, steering file
 *   2. cv_insitu_set_grid     this rank's block of the curvilinear grid (x, y, z arrays;
 *                             cv_insitu_set_grid_interleaved for one xyz array)
 *      cv_insitu_set_field    its named fields (once; the memory is read in place)
 *   3. cv_insitu_execute      every time step: visualise (when a script asks) and steer
 *   4. cv_insitu_finalize
 *
 * The simulation's arrays are wrapped, not copied: they must stay allocated at the same
 * address from set_grid/set_field until finalize, and the simulation updates them in place.
 * Every function returns CV_INSITU_OK or an error code, with a message in
 * cv_insitu_last_error(); none aborts, so a mistake in the in-situ setup never takes the
 * simulation down (it may just go on without visualisation). Functions 1, 3 and 4 are
 * collective over the communicator.
 *
 * Indexing: blocks are described in the global point index space (i fastest, then j,
 * then k); a block's ghost layers are the point layers its neighbours own. Fortran codes
 * use the module curvilinear_insitu (CurvilinearInSitu.f90) instead of this header.
 *
 * Not thread-safe: call from one thread per process.
 */
#ifndef CurvilinearInSitu_h
#define CurvilinearInSitu_h

#include "vtkCurvilinearVolumeInSituModule.h" /* for the export macro */

#include <mpi.h>

#ifdef __cplusplus
extern "C"
{
#endif

  /** Status codes. */
  enum cv_insitu_status
  {
    CV_INSITU_OK = 0,
    CV_INSITU_ERROR_NULL_POINTER = 1, /* a required pointer argument is NULL */
    CV_INSITU_ERROR_SIZE = 2,         /* dimensions, extents or value counts do not fit */
    CV_INSITU_ERROR_ORDER = 3,        /* called out of order (e.g. execute before set_grid) */
    CV_INSITU_ERROR_ARGUMENT = 4,     /* another invalid argument (unknown association...) */
    CV_INSITU_ERROR_CATALYST = 5,     /* Catalyst or a script failed */
    CV_INSITU_NOT_FOUND = 6           /* cv_insitu_get_parameter: no such steering entry */
  };

  /** Where a field lives. */
  enum cv_insitu_association
  {
    CV_INSITU_POINTS = 0,
    CV_INSITU_CELLS = 1
  };

  /** An in-situ session; opaque. */
  typedef struct cv_insitu_context cv_insitu_context;

  /**
   * Starts Catalyst on `comm` with `script_count` Catalyst Python scripts (version 1 or 2)
   * and, when `steering_file` is neither NULL nor empty, the steering file re-read before
   * every step. On success *context is the new session. Catalyst can be started once per
   * process (a ParaView limitation): a second initialize after finalize fails with
   * CV_INSITU_ERROR_ORDER.
   */
  VTKCURVILINEARVOLUMEINSITU_EXPORT int cv_insitu_initialize(const char* const* scripts,
    int script_count, MPI_Comm comm, const char* steering_file, cv_insitu_context** context);

  /**
   * Hands over this rank's block: global point dimensions, the global index of the
   * block's first point, the block's point dimensions (ghosts included), the ghost point
   * layers on each side (lower i, upper i, lower j, upper j, lower k, upper k) and the
   * coordinates of its points, i fastest. Replaces a previous grid and its fields.
   */
  VTKCURVILINEARVOLUMEINSITU_EXPORT int cv_insitu_set_grid(cv_insitu_context* context,
    const int global_dimensions[3], const int offset[3], const int dimensions[3],
    const int ghost_layers[6], const double* x, const double* y, const double* z);

  /**
   * cv_insitu_set_grid for coordinates stored interleaved: x, y, z of each point in turn
   * (3 values per point, points i fastest). Also used in place. Renders faster than
   * separate arrays (ParaView and the ray caster read it directly; InSitu/README.md).
   */
  VTKCURVILINEARVOLUMEINSITU_EXPORT int cv_insitu_set_grid_interleaved(cv_insitu_context* context,
    const int global_dimensions[3], const int offset[3], const int dimensions[3],
    const int ghost_layers[6], const double* xyz);

  /**
   * Hands over a named field of the block: `count` values, one per point
   * (CV_INSITU_POINTS) or per cell (CV_INSITU_CELLS) of the block, ghosts included.
   */
  VTKCURVILINEARVOLUMEINSITU_EXPORT int cv_insitu_set_field(cv_insitu_context* context,
    const char* name, int association, const double* values, long long count);

  /**
   * One time step: re-reads the steering file, then runs the Catalyst pipelines if any
   * wants this step (rendering, writing images, Catalyst Live).
   */
  VTKCURVILINEARVOLUMEINSITU_EXPORT int cv_insitu_execute(
    cv_insitu_context* context, long long step, double time);

  /** Ends Catalyst, frees the session and sets *context to NULL. */
  VTKCURVILINEARVOLUMEINSITU_EXPORT int cv_insitu_finalize(cv_insitu_context** context);

  /** The message of the last failed call in this process ("" after a success). */
  VTKCURVILINEARVOLUMEINSITU_EXPORT const char* cv_insitu_last_error(void);

  /**
   * The first value of the steering entry `name` as of the last execute (or initialize):
   * CV_INSITU_OK and *value set, or CV_INSITU_NOT_FOUND and *value untouched.
   */
  VTKCURVILINEARVOLUMEINSITU_EXPORT int cv_insitu_get_parameter(
    cv_insitu_context* context, const char* name, double* value);

  /**
   * Statistics: steps executed, steps on which the pipelines ran, and the wall seconds
   * spent in cv_insitu_execute in total and in the last call. Any pointer may be NULL.
   */
  VTKCURVILINEARVOLUMEINSITU_EXPORT int cv_insitu_get_statistics(cv_insitu_context* context,
    long long* steps, long long* processed_steps, double* seconds, double* last_seconds);

  /** Writes this rank's block with its fields as a VTK .vts file (for checking). */
  VTKCURVILINEARVOLUMEINSITU_EXPORT int cv_insitu_write_block(
    cv_insitu_context* context, const char* file_name);

  /** For the Fortran binding: cv_insitu_initialize with a Fortran MPI communicator. */
  VTKCURVILINEARVOLUMEINSITU_EXPORT int cv_insitu_initialize_fortran(
    const char* script, MPI_Fint comm, const char* steering_file, cv_insitu_context** context);

#ifdef __cplusplus
}
#endif

#endif
