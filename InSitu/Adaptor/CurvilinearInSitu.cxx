// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// The C API (CurvilinearInSitu.h) over vtkCurvilinearInSituAdaptor: argument checks,
// status codes and messages. Nothing may throw or abort through here.
#include "CurvilinearInSitu.h"

#include "vtkCurvilinearInSituAdaptor.h"
#include "vtkCurvilinearSteeringFile.h"
#include "vtkMPI.h"
#include "vtkSmartPointer.h"

#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

struct cv_insitu_context
{
  vtkSmartPointer<vtkCurvilinearInSituAdaptor> Adaptor;
};

namespace
{
std::string LastError;
/// Catalyst (ParaView's process module and Python) starts once per process.
bool CatalystStarted = false;

int Status(int status, const std::string& message = std::string())
{
  LastError = message;
  return status;
}

int FromAdaptor(bool ok, vtkCurvilinearInSituAdaptor* adaptor, int failure)
{
  return ok ? Status(CV_INSITU_OK) : Status(failure, adaptor->GetLastError());
}

/// Runs `body`, turning any C++ exception into an error status.
template <typename Body>
int Guarded(const char* function, Body body)
{
  try
  {
    return body();
  }
  catch (const std::exception& error)
  {
    return Status(CV_INSITU_ERROR_CATALYST, std::string(function) + ": " + error.what());
  }
  catch (...)
  {
    return Status(CV_INSITU_ERROR_CATALYST, std::string(function) + ": unknown exception");
  }
}

int CheckContext(const char* function, cv_insitu_context* context)
{
  if (!context || !context->Adaptor)
  {
    return Status(CV_INSITU_ERROR_NULL_POINTER,
      std::string(function) + ": the context is NULL (not initialised, or finalised)");
  }
  return CV_INSITU_OK;
}

int Initialize(const std::vector<std::string>& scripts, MPI_Comm* comm, const char* steering,
  cv_insitu_context** context)
{
  if (!context)
  {
    return Status(
      CV_INSITU_ERROR_NULL_POINTER, "cv_insitu_initialize: no place to return the context (NULL)");
  }
  *context = nullptr;
  if (CatalystStarted)
  {
    return Status(CV_INSITU_ERROR_ORDER,
      "cv_insitu_initialize: Catalyst was already started in this process (it can be "
      "initialised once per process)");
  }
  int mpiInitialized = 0;
  MPI_Initialized(&mpiInitialized);
  if (!mpiInitialized)
  {
    return Status(CV_INSITU_ERROR_ORDER, "cv_insitu_initialize: call MPI_Init first");
  }
  auto adaptor = vtkSmartPointer<vtkCurvilinearInSituAdaptor>::New();
  adaptor->SetSteeringFileName(steering ? steering : "");
  // The web view is an option of this call through the environment, so that every code
  // instrumented with the four calls gets it without a new argument.
  const char* web = std::getenv("CV_INSITU_WEB");
  adaptor->SetWebAddress(web ? web : "");
  vtkMPICommunicatorOpaqueComm opaque(comm);
  const bool ok = adaptor->Initialize(scripts, &opaque);
  if (!ok)
  {
    const bool missingScript = adaptor->GetLastError().find("cannot read") != std::string::npos ||
      adaptor->GetLastError().find("no Catalyst script") != std::string::npos;
    std::string message = adaptor->GetLastError(); // "Initialize: ..."
    message[0] = 'i';
    return Status(
      missingScript ? CV_INSITU_ERROR_ARGUMENT : CV_INSITU_ERROR_CATALYST, "cv_insitu_" + message);
  }
  CatalystStarted = true;
  *context = new cv_insitu_context{ adaptor };
  return Status(CV_INSITU_OK);
}
}

//------------------------------------------------------------------------------
int cv_insitu_initialize(const char* const* scripts, int script_count, MPI_Comm comm,
  const char* steering_file, cv_insitu_context** context)
{
  return Guarded("cv_insitu_initialize",
    [&]()
    {
      if (script_count < 1)
      {
        if (context)
        {
          *context = nullptr;
        }
        return Status(CV_INSITU_ERROR_ARGUMENT,
          "cv_insitu_initialize: at least one Catalyst script is needed, got " +
            std::to_string(script_count));
      }
      if (!scripts)
      {
        return Status(CV_INSITU_ERROR_NULL_POINTER, "cv_insitu_initialize: scripts is NULL");
      }
      std::vector<std::string> names;
      for (int n = 0; n < script_count; ++n)
      {
        if (!scripts[n])
        {
          return Status(CV_INSITU_ERROR_NULL_POINTER,
            "cv_insitu_initialize: script " + std::to_string(n) + " is NULL");
        }
        names.emplace_back(scripts[n]);
      }
      return Initialize(names, &comm, steering_file, context);
    });
}

//------------------------------------------------------------------------------
int cv_insitu_initialize_fortran(
  const char* script, MPI_Fint comm, const char* steering_file, cv_insitu_context** context)
{
  return Guarded("cv_insitu_initialize",
    [&]()
    {
      if (!script)
      {
        return Status(CV_INSITU_ERROR_NULL_POINTER, "cv_insitu_initialize: script is NULL");
      }
      int mpiInitialized = 0;
      MPI_Initialized(&mpiInitialized);
      if (!mpiInitialized)
      {
        return Status(CV_INSITU_ERROR_ORDER, "cv_insitu_initialize: call MPI_Init first");
      }
      MPI_Comm c = MPI_Comm_f2c(comm);
      return Initialize({ std::string(script) }, &c, steering_file, context);
    });
}

//------------------------------------------------------------------------------
int cv_insitu_set_grid(cv_insitu_context* context, const int global_dimensions[3],
  const int offset[3], const int dimensions[3], const int ghost_layers[6], const double* x,
  const double* y, const double* z)
{
  return Guarded("cv_insitu_set_grid",
    [&]()
    {
      if (int status = CheckContext("cv_insitu_set_grid", context))
      {
        return status;
      }
      vtkCurvilinearInSituAdaptor* adaptor = context->Adaptor;
      const bool ok =
        adaptor->SetGrid(global_dimensions, offset, dimensions, ghost_layers, x, y, z);
      const bool null =
        !global_dimensions || !offset || !dimensions || !ghost_layers || !x || !y || !z;
      return FromAdaptor(ok, adaptor, null ? CV_INSITU_ERROR_NULL_POINTER : CV_INSITU_ERROR_SIZE);
    });
}

//------------------------------------------------------------------------------
int cv_insitu_set_grid_interleaved(cv_insitu_context* context, const int global_dimensions[3],
  const int offset[3], const int dimensions[3], const int ghost_layers[6], const double* xyz)
{
  return Guarded("cv_insitu_set_grid_interleaved",
    [&]()
    {
      if (int status = CheckContext("cv_insitu_set_grid_interleaved", context))
      {
        return status;
      }
      vtkCurvilinearInSituAdaptor* adaptor = context->Adaptor;
      const bool ok =
        adaptor->SetInterleavedGrid(global_dimensions, offset, dimensions, ghost_layers, xyz);
      const bool null = !global_dimensions || !offset || !dimensions || !ghost_layers || !xyz;
      return FromAdaptor(ok, adaptor, null ? CV_INSITU_ERROR_NULL_POINTER : CV_INSITU_ERROR_SIZE);
    });
}

//------------------------------------------------------------------------------
int cv_insitu_set_field(cv_insitu_context* context, const char* name, int association,
  const double* values, long long count)
{
  return Guarded("cv_insitu_set_field",
    [&]()
    {
      if (int status = CheckContext("cv_insitu_set_field", context))
      {
        return status;
      }
      vtkCurvilinearInSituAdaptor* adaptor = context->Adaptor;
      const bool ok = adaptor->SetField(name, association, values, count);
      int failure = CV_INSITU_ERROR_SIZE;
      if (!adaptor->HasGrid())
      {
        failure = CV_INSITU_ERROR_ORDER;
      }
      else if (!name || !values)
      {
        failure = CV_INSITU_ERROR_NULL_POINTER;
      }
      else if (!*name || (association != CV_INSITU_POINTS && association != CV_INSITU_CELLS) ||
        adaptor->GetLastError().find("reserved") != std::string::npos)
      {
        failure = CV_INSITU_ERROR_ARGUMENT;
      }
      return FromAdaptor(ok, adaptor, failure);
    });
}

//------------------------------------------------------------------------------
int cv_insitu_execute(cv_insitu_context* context, long long step, double time)
{
  return Guarded("cv_insitu_execute",
    [&]()
    {
      if (int status = CheckContext("cv_insitu_execute", context))
      {
        return status;
      }
      vtkCurvilinearInSituAdaptor* adaptor = context->Adaptor;
      if (!adaptor->HasGrid())
      {
        return Status(CV_INSITU_ERROR_ORDER, "cv_insitu_execute: call cv_insitu_set_grid first");
      }
      return FromAdaptor(adaptor->Execute(step, time), adaptor, CV_INSITU_ERROR_CATALYST);
    });
}

//------------------------------------------------------------------------------
int cv_insitu_finalize(cv_insitu_context** context)
{
  return Guarded("cv_insitu_finalize",
    [&]()
    {
      if (!context)
      {
        return Status(CV_INSITU_ERROR_NULL_POINTER, "cv_insitu_finalize: context is NULL");
      }
      if (int status = CheckContext("cv_insitu_finalize", *context))
      {
        return status;
      }
      vtkCurvilinearInSituAdaptor* adaptor = (*context)->Adaptor;
      const bool ok = adaptor->Finalize();
      const std::string message = adaptor->GetLastError();
      delete *context;
      *context = nullptr;
      return ok ? Status(CV_INSITU_OK) : Status(CV_INSITU_ERROR_CATALYST, message);
    });
}

//------------------------------------------------------------------------------
const char* cv_insitu_last_error(void)
{
  return LastError.c_str();
}

//------------------------------------------------------------------------------
int cv_insitu_get_parameter(cv_insitu_context* context, const char* name, double* value)
{
  return Guarded("cv_insitu_get_parameter",
    [&]()
    {
      if (int status = CheckContext("cv_insitu_get_parameter", context))
      {
        return status;
      }
      if (!name || !value)
      {
        return Status(CV_INSITU_ERROR_NULL_POINTER,
          std::string("cv_insitu_get_parameter: ") + (!name ? "name" : "value") + " is NULL");
      }
      std::vector<double> values;
      if (!context->Adaptor->GetSteering()->GetValues(name, values))
      {
        return Status(CV_INSITU_NOT_FOUND,
          std::string("cv_insitu_get_parameter: no steering entry '") + name + "'");
      }
      *value = values.front();
      return Status(CV_INSITU_OK);
    });
}

//------------------------------------------------------------------------------
int cv_insitu_get_statistics(cv_insitu_context* context, long long* steps,
  long long* processed_steps, double* seconds, double* last_seconds)
{
  return Guarded("cv_insitu_get_statistics",
    [&]()
    {
      if (int status = CheckContext("cv_insitu_get_statistics", context))
      {
        return status;
      }
      vtkCurvilinearInSituAdaptor* adaptor = context->Adaptor;
      if (steps)
      {
        *steps = adaptor->GetNumberOfSteps();
      }
      if (processed_steps)
      {
        *processed_steps = adaptor->GetNumberOfCoProcessedSteps();
      }
      if (seconds)
      {
        *seconds = adaptor->GetInSituSeconds();
      }
      if (last_seconds)
      {
        *last_seconds = adaptor->GetLastStepSeconds();
      }
      return Status(CV_INSITU_OK);
    });
}

//------------------------------------------------------------------------------
int cv_insitu_write_block(cv_insitu_context* context, const char* file_name)
{
  return Guarded("cv_insitu_write_block",
    [&]()
    {
      if (int status = CheckContext("cv_insitu_write_block", context))
      {
        return status;
      }
      if (!file_name)
      {
        return Status(CV_INSITU_ERROR_NULL_POINTER, "cv_insitu_write_block: file_name is NULL");
      }
      vtkCurvilinearInSituAdaptor* adaptor = context->Adaptor;
      if (!adaptor->HasGrid())
      {
        return Status(
          CV_INSITU_ERROR_ORDER, "cv_insitu_write_block: call cv_insitu_set_grid first");
      }
      return FromAdaptor(adaptor->WriteBlock(file_name), adaptor, CV_INSITU_ERROR_ARGUMENT);
    });
}
