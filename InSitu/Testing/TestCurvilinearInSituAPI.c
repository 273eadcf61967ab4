// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/* The C API's error paths and a short successful run (CurvilinearInSitu.h), in C, as a
   simulation would call it. Catalyst runs a script that renders nothing
   (empty_pipeline.py), so no display is needed. Every failing call must return the
   expected status with a message, every successful one CV_INSITU_OK with no message.

   usage: TestCurvilinearInSituAPI EMPTY_PIPELINE.py WORK_FOLDER */
#include "CurvilinearInSitu.h"

#include <mpi.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures = 0;

/* Checks a call's status and, for failures, that the message contains `words`. */
static void expect(int status, int expected, const char* words, const char* what)
{
  const char* message = cv_insitu_last_error();
  int good = status == expected;
  if (expected == CV_INSITU_OK)
    good = good && message[0] == '\0';
  else
    good = good && message[0] != '\0' && (!words || strstr(message, words));
  printf("%s %s: status %d (expected %d) \"%s\"\n", good ? "ok  " : "FAIL", what, status, expected,
    message);
  failures += !good;
}

int main(int argc, char** argv)
{
  MPI_Init(&argc, &argv);
  if (argc < 3)
  {
    fprintf(stderr, "usage: %s EMPTY_PIPELINE.py WORK_FOLDER\n", argv[0]);
    return 2;
  }
  const char* script = argv[1];
  char steering[4096], block[4096];
  snprintf(steering, sizeof(steering), "%s/api_steering.txt", argv[2]);
  snprintf(block, sizeof(block), "%s/api_block.vts", argv[2]);
  FILE* file = fopen(steering, "w");
  fprintf(file, "# steering for the API test\nwind_speed = 12.5\ncolor_range = 0 2\nnot a line\n");
  fclose(file);

  /* A small block: 6 x 5 x 4 points, offset 3 in a 12 x 5 x 4 grid, one ghost plane below. */
  enum
  {
    NI = 6,
    NJ = 5,
    NK = 4,
    POINTS = NI * NJ * NK,
    CELLS = (NI - 1) * (NJ - 1) * (NK - 1)
  };
  static double x[POINTS], y[POINTS], z[POINTS], conc[POINTS], cellValues[CELLS];
  for (int n = 0; n < POINTS; ++n)
  {
    x[n] = 3 + n % NI;
    y[n] = (n / NI) % NJ;
    z[n] = n / (NI * NJ) + 0.1 * x[n];
    conc[n] = n;
  }
  const int global[3] = { 12, NJ, NK }, offset[3] = { 3, 0, 0 }, dims[3] = { NI, NJ, NK };
  const int ghosts[6] = { 1, 0, 0, 0, 0, 0 };
  cv_insitu_context* none = NULL;

  /* Before initialise: every call on no context fails cleanly. */
  expect(cv_insitu_set_grid(NULL, global, offset, dims, ghosts, x, y, z),
    CV_INSITU_ERROR_NULL_POINTER, "context is NULL", "set_grid without context");
  expect(cv_insitu_set_field(NULL, "conc", CV_INSITU_POINTS, conc, POINTS),
    CV_INSITU_ERROR_NULL_POINTER, "context is NULL", "set_field without context");
  expect(cv_insitu_execute(NULL, 1, 0.0), CV_INSITU_ERROR_NULL_POINTER, "context",
    "execute without context");
  expect(
    cv_insitu_finalize(&none), CV_INSITU_ERROR_NULL_POINTER, "context", "finalize without context");
  expect(cv_insitu_finalize(NULL), CV_INSITU_ERROR_NULL_POINTER, "NULL", "finalize(NULL)");

  /* Initialise with bad arguments. */
  cv_insitu_context* context = NULL;
  const char* scripts[1] = { script };
  const char* missing[1] = { "/nonexistent/script.py" };
  const char* nulls[1] = { NULL };
  expect(cv_insitu_initialize(scripts, 0, MPI_COMM_WORLD, NULL, &context), CV_INSITU_ERROR_ARGUMENT,
    "at least one", "initialize with no script");
  expect(cv_insitu_initialize(NULL, 1, MPI_COMM_WORLD, NULL, &context),
    CV_INSITU_ERROR_NULL_POINTER, "NULL", "initialize with scripts NULL");
  expect(cv_insitu_initialize(nulls, 1, MPI_COMM_WORLD, NULL, &context),
    CV_INSITU_ERROR_NULL_POINTER, "script 0", "initialize with a NULL script");
  expect(cv_insitu_initialize(scripts, 1, MPI_COMM_WORLD, NULL, NULL), CV_INSITU_ERROR_NULL_POINTER,
    "context", "initialize without a place for the context");
  expect(cv_insitu_initialize(missing, 1, MPI_COMM_WORLD, NULL, &context), CV_INSITU_ERROR_ARGUMENT,
    "cannot read", "initialize with a missing script");

  /* Initialise properly. */
  expect(cv_insitu_initialize(scripts, 1, MPI_COMM_WORLD, steering, &context), CV_INSITU_OK, NULL,
    "initialize");
  if (!context)
  {
    printf("FAIL no context\n");
    return 1;
  }
  double value = 0.0;
  expect(cv_insitu_get_parameter(context, "wind_speed", &value), CV_INSITU_OK, NULL,
    "get_parameter wind_speed");
  if (value != 12.5)
  {
    printf("FAIL wind_speed is %g, not 12.5\n", value);
    ++failures;
  }
  expect(cv_insitu_get_parameter(context, "emission_rate", &value), CV_INSITU_NOT_FOUND,
    "no steering entry", "get_parameter of a missing entry");
  expect(cv_insitu_get_parameter(context, "wind_speed", NULL), CV_INSITU_ERROR_NULL_POINTER,
    "value", "get_parameter without a place for the value");

  /* Out of order: fields and steps need a grid. */
  expect(cv_insitu_execute(context, 1, 0.0), CV_INSITU_ERROR_ORDER, "set_grid",
    "execute before set_grid");
  expect(cv_insitu_set_field(context, "conc", CV_INSITU_POINTS, conc, POINTS),
    CV_INSITU_ERROR_ORDER, "before SetGrid", "set_field before set_grid");
  expect(cv_insitu_write_block(context, block), CV_INSITU_ERROR_ORDER, "set_grid",
    "write_block before set_grid");

  /* Bad grids. */
  const int one[3] = { 1, NJ, NK }, outside[3] = { 8, 0, 0 }, tooMany[6] = { 3, 3, 0, 0, 0, 0 };
  const int negative[6] = { -1, 0, 0, 0, 0, 0 };
  expect(cv_insitu_set_grid(context, global, offset, dims, ghosts, x, NULL, z),
    CV_INSITU_ERROR_NULL_POINTER, "y coordinates", "set_grid with y NULL");
  expect(cv_insitu_set_grid(context, global, NULL, dims, ghosts, x, y, z),
    CV_INSITU_ERROR_NULL_POINTER, "null pointer", "set_grid with offset NULL");
  expect(cv_insitu_set_grid(context, global, offset, one, ghosts, x, y, z), CV_INSITU_ERROR_SIZE,
    "at least 2 points", "set_grid with a flat block");
  expect(cv_insitu_set_grid(context, global, outside, dims, ghosts, x, y, z), CV_INSITU_ERROR_SIZE,
    "outside the global grid", "set_grid with the block outside the grid");
  expect(cv_insitu_set_grid(context, global, offset, dims, tooMany, x, y, z), CV_INSITU_ERROR_SIZE,
    "leave no point", "set_grid with only ghosts");
  expect(cv_insitu_set_grid(context, global, offset, dims, negative, x, y, z), CV_INSITU_ERROR_SIZE,
    "ghost layers", "set_grid with negative ghost layers");
  static double xyz[3 * POINTS];
  for (int n = 0; n < POINTS; ++n)
  {
    xyz[3 * n] = x[n];
    xyz[3 * n + 1] = y[n];
    xyz[3 * n + 2] = z[n];
  }
  expect(cv_insitu_set_grid_interleaved(context, global, offset, dims, ghosts, NULL),
    CV_INSITU_ERROR_NULL_POINTER, "coordinates", "set_grid_interleaved with xyz NULL");
  expect(cv_insitu_set_grid_interleaved(context, global, outside, dims, ghosts, xyz),
    CV_INSITU_ERROR_SIZE, "outside the global grid", "set_grid_interleaved outside the grid");
  expect(cv_insitu_set_grid_interleaved(context, global, offset, dims, ghosts, xyz), CV_INSITU_OK,
    NULL, "set_grid_interleaved");
  /* The separate-array grid replaces it (and drops its fields). */
  expect(cv_insitu_set_grid(context, global, offset, dims, ghosts, x, y, z), CV_INSITU_OK, NULL,
    "set_grid");

  /* Bad fields. */
  expect(cv_insitu_set_field(context, NULL, CV_INSITU_POINTS, conc, POINTS),
    CV_INSITU_ERROR_NULL_POINTER, "no name", "set_field without a name");
  expect(cv_insitu_set_field(context, "conc", CV_INSITU_POINTS, NULL, POINTS),
    CV_INSITU_ERROR_NULL_POINTER, "null pointer", "set_field with values NULL");
  expect(cv_insitu_set_field(context, "conc", CV_INSITU_POINTS, conc, POINTS - 1),
    CV_INSITU_ERROR_SIZE, "119 values but the block has 120 points",
    "set_field with a short array");
  expect(cv_insitu_set_field(context, "conc", CV_INSITU_CELLS, conc, POINTS), CV_INSITU_ERROR_SIZE,
    "60 cells", "set_field: point count for a cell field");
  expect(cv_insitu_set_field(context, "conc", 7, conc, POINTS), CV_INSITU_ERROR_ARGUMENT,
    "association 7", "set_field with an unknown association");
  expect(cv_insitu_set_field(context, "vtkGhostType", CV_INSITU_POINTS, conc, POINTS),
    CV_INSITU_ERROR_ARGUMENT, "reserved", "set_field named vtkGhostType");
  expect(cv_insitu_set_field(context, "", CV_INSITU_POINTS, conc, POINTS), CV_INSITU_ERROR_ARGUMENT,
    "no name", "set_field with an empty name");
  expect(cv_insitu_set_field(context, "conc", CV_INSITU_POINTS, conc, POINTS), CV_INSITU_OK, NULL,
    "set_field (points)");
  expect(cv_insitu_set_field(context, "cellValues", CV_INSITU_CELLS, cellValues, CELLS),
    CV_INSITU_OK, NULL, "set_field (cells)");

  /* Steps, the block on disk, statistics. */
  for (int step = 1; step <= 3; ++step)
  {
    conc[0] = step; /* in place, as a simulation does */
    expect(cv_insitu_execute(context, step, 0.5 * step), CV_INSITU_OK, NULL, "execute");
  }
  expect(cv_insitu_write_block(context, NULL), CV_INSITU_ERROR_NULL_POINTER, "file_name",
    "write_block without a file name");
  expect(cv_insitu_write_block(context, block), CV_INSITU_OK, NULL, "write_block");
  long long steps = 0, processed = 0;
  double seconds = -1.0;
  expect(cv_insitu_get_statistics(context, &steps, &processed, &seconds, NULL), CV_INSITU_OK, NULL,
    "get_statistics");
  if (steps != 3 || processed != 3 || seconds < 0.0)
  {
    printf("FAIL statistics: %lld steps, %lld processed, %g s\n", steps, processed, seconds);
    ++failures;
  }

  /* Finalise, then every call fails cleanly again; Catalyst cannot start twice. */
  expect(cv_insitu_finalize(&context), CV_INSITU_OK, NULL, "finalize");
  if (context)
  {
    printf("FAIL finalize left the context set\n");
    ++failures;
  }
  expect(cv_insitu_finalize(&context), CV_INSITU_ERROR_NULL_POINTER, "context", "finalize twice");
  expect(cv_insitu_execute(context, 4, 2.0), CV_INSITU_ERROR_NULL_POINTER, "context",
    "execute after finalize");
  expect(cv_insitu_initialize(scripts, 1, MPI_COMM_WORLD, NULL, &context), CV_INSITU_ERROR_ORDER,
    "once per process", "initialize after finalize");

  printf("%s: %d failure(s)\n", failures ? "FAIL" : "PASS", failures);
  MPI_Finalize();
  return failures ? 1 : 0;
}
