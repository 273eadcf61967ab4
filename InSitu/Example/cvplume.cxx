// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// cvplume: the example simulation instrumented with the four in-situ calls
// (CurvilinearInSitu.h): initialise, hand over grid and field, execute every step,
// finalise. Everything about VTK and Catalyst stays behind that API; this file shows all
// a simulation code has to add. Run `cvplume --help` for the options.
#include "CurvilinearInSitu.h"
#include "PlumeModel.h"

#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace
{
double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Options
{
  PlumeSettings Settings;
  long long Steps = 200;
  int Every = 50;
  int Size[2] = { 0, 0 };
  std::vector<std::string> Scripts;
  std::string Output = "insitu";
  std::string Steering;
  std::string Live;
  std::string Web;
  std::string Summary;
  std::string Dump;
  long long DumpStep = -1;
  bool InSitu = true;
  bool Interleaved = true;
};

const char* const Usage =
  "usage: cvplume [options]\n"
  "  --dims NI NJ NK      grid points (default 67 47 37)\n"
  "  --steps N            time steps (default 200)\n"
  "  --every N            image every N steps, for the default script (default 50)\n"
  "  --size W H           image size for the default script (default: the scene's)\n"
  "  --output DIR         where the default script writes its images (default insitu)\n"
  "  --script FILE        Catalyst script (repeatable; default Scripts/plume_volume.py)\n"
  "  --steering FILE      steering file re-read every step (InSitu/README.md)\n"
  "  --live HOST:PORT     Catalyst Live: connect to a ParaView GUI listening there\n"
  "  --web [HOST:]PORT    serve the live page there from rank 0 (host default 127.0.0.1)\n"
  "  --wind U             wind speed at the top (m/s, default 8)\n"
  "  --emission Q         emission rate (default 1)\n"
  "  --dump STEP FILE     write this rank's block (.vts) after STEP (FILE_rank.vts in parallel)\n"
  "  --summary FILE       write the run summary as JSON\n"
  "  --coordinates separate|interleaved\n"
  "                       hand over x, y, z arrays or one xyz array (default interleaved)\n"
  "  --no-insitu          run the simulation alone (for timing)\n";

bool Parse(int argc, char** argv, Options& options)
{
  for (int n = 1; n < argc; ++n)
  {
    const std::string arg = argv[n];
    auto need = [&](int count)
    {
      if (n + count >= argc)
      {
        std::fprintf(stderr, "cvplume: %s needs %d value(s)\n%s", arg.c_str(), count, Usage);
        std::exit(2);
      }
    };
    if (arg == "--dims")
    {
      need(3);
      for (int a = 0; a < 3; ++a)
        options.Settings.Dimensions[a] = std::atoi(argv[++n]);
    }
    else if (arg == "--steps")
      need(1), options.Steps = std::atoll(argv[++n]);
    else if (arg == "--every")
      need(1), options.Every = std::atoi(argv[++n]);
    else if (arg == "--size")
    {
      need(2);
      options.Size[0] = std::atoi(argv[++n]);
      options.Size[1] = std::atoi(argv[++n]);
    }
    else if (arg == "--output")
      need(1), options.Output = argv[++n];
    else if (arg == "--script")
      need(1), options.Scripts.emplace_back(argv[++n]);
    else if (arg == "--steering")
      need(1), options.Steering = argv[++n];
    else if (arg == "--live")
      need(1), options.Live = argv[++n];
    else if (arg == "--web")
      need(1), options.Web = argv[++n];
    else if (arg == "--wind")
      need(1), options.Settings.WindSpeed = std::atof(argv[++n]);
    else if (arg == "--emission")
      need(1), options.Settings.EmissionRate = std::atof(argv[++n]);
    else if (arg == "--dump")
    {
      need(2);
      options.DumpStep = std::atoll(argv[++n]);
      options.Dump = argv[++n];
    }
    else if (arg == "--summary")
      need(1), options.Summary = argv[++n];
    else if (arg == "--coordinates")
    {
      need(1);
      const std::string layout = argv[++n];
      if (layout != "separate" && layout != "interleaved")
      {
        std::fprintf(stderr, "cvplume: --coordinates is separate or interleaved\n");
        return false;
      }
      options.Interleaved = layout == "interleaved";
    }
    else if (arg == "--no-insitu")
      options.InSitu = false;
    else
    {
      std::fprintf(stderr, "%s", Usage);
      return false;
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    if (options.Settings.Dimensions[a] < 3)
    {
      std::fprintf(stderr, "cvplume: --dims must be at least 3 along each axis\n");
      return false;
    }
  }
  if (options.Scripts.empty())
  {
    options.Scripts.emplace_back(CVPLUME_DEFAULT_SCRIPT);
  }
  return options.Steps >= 0 && options.Every > 0;
}

/// Settings for the default script (Scripts/plume_volume.py reads them).
void ConfigureDefaultScript(const Options& options)
{
  setenv("CV_INSITU_OUTPUT", options.Output.c_str(), 1);
  setenv("CV_INSITU_SCENE", CVPLUME_DEFAULT_SCENE, 0);
  setenv("CV_INSITU_EVERY", std::to_string(options.Every).c_str(), 1);
  if (options.Size[0] > 0 && options.Size[1] > 0)
  {
    const std::string size =
      std::to_string(options.Size[0]) + " " + std::to_string(options.Size[1]);
    setenv("CV_INSITU_SIZE", size.c_str(), 1);
  }
  if (!options.Live.empty())
  {
    setenv("CV_INSITU_LIVE", options.Live.c_str(), 1);
  }
  if (!options.Web.empty())
  {
    // The API's web option (InSitu/README.md), and the simulation's own parameters the
    // page offers: name, lowest, highest, current value, label.
    setenv("CV_INSITU_WEB", options.Web.c_str(), 1);
    const std::string parameters = "emission_rate 0 20 " +
      std::to_string(options.Settings.EmissionRate) + " Emission rate;wind_speed 0.5 30 " +
      std::to_string(options.Settings.WindSpeed) + " Wind at the top (m/s)";
    setenv("CV_INSITU_WEB_PARAMETERS", parameters.c_str(), 0);
  }
}

/// A steering change the simulation or its scripts applied, for the summary.
struct Change
{
  long long Step;
  std::string Name;
  double Value;
};

/// Applies the steering file's simulation parameters; prints and records what changed.
void Steer(cv_insitu_context* insitu, PlumeModel& model, long long step, int rank,
  std::vector<Change>& changes)
{
  double value = 0.0;
  if (cv_insitu_get_parameter(insitu, "wind_speed", &value) == CV_INSITU_OK &&
    value != model.GetWindSpeed())
  {
    if (rank == 0)
      std::printf(
        "steering: after step %lld wind_speed %g -> %g\n", step, model.GetWindSpeed(), value);
    model.SetWindSpeed(value);
    changes.push_back({ step, "wind_speed", value });
  }
  if (cv_insitu_get_parameter(insitu, "emission_rate", &value) == CV_INSITU_OK &&
    value != model.GetEmissionRate())
  {
    if (rank == 0)
      std::printf(
        "steering: after step %lld emission_rate %g -> %g\n", step, model.GetEmissionRate(), value);
    model.SetEmissionRate(value);
    changes.push_back({ step, "emission_rate", value });
  }
}

/// Records changes of the view's steering entries (the scripts apply them), for the summary.
void RecordViewChanges(cv_insitu_context* insitu, long long step, std::vector<Change>& changes,
  std::vector<std::pair<std::string, double>>& last)
{
  for (auto& entry : last)
  {
    double value = 0.0;
    if (cv_insitu_get_parameter(insitu, entry.first.c_str(), &value) == CV_INSITU_OK &&
      value != entry.second)
    {
      entry.second = value;
      changes.push_back({ step, entry.first, value });
    }
  }
}
}

int main(int argc, char** argv)
{
  MPI_Init(&argc, &argv);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  Options options;
  if (!Parse(argc, argv, options))
  {
    MPI_Finalize();
    return 2;
  }
  if (options.Settings.Dimensions[0] < 2 * ranks)
  {
    if (rank == 0)
      std::fprintf(stderr, "cvplume: %d ranks need at least %d points along x\n", ranks, 2 * ranks);
    MPI_Finalize();
    return 2;
  }
  PlumeModel model(options.Settings, MPI_COMM_WORLD);

  // --- 1. initialise -------------------------------------------------------------------
  cv_insitu_context* insitu = nullptr;
  if (options.InSitu)
  {
    ConfigureDefaultScript(options);
    std::vector<const char*> scripts;
    for (const std::string& script : options.Scripts)
      scripts.push_back(script.c_str());
    if (cv_insitu_initialize(scripts.data(), static_cast<int>(scripts.size()), MPI_COMM_WORLD,
          options.Steering.c_str(), &insitu) != CV_INSITU_OK)
    {
      // The simulation goes on without in-situ visualisation.
      if (rank == 0)
        std::fprintf(stderr, "cvplume: in situ disabled: %s\n", cv_insitu_last_error());
      insitu = nullptr;
    }
  }
  // --- 2. hand over the grid and the field (wrapped, updated in place) -----------------
  if (insitu &&
    ((options.Interleaved
         ? cv_insitu_set_grid_interleaved(insitu, model.GlobalDimensions(), model.Offset(),
             model.Dimensions(), model.GhostLayers(), model.XYZ())
         : cv_insitu_set_grid(insitu, model.GlobalDimensions(), model.Offset(), model.Dimensions(),
             model.GhostLayers(), model.X(), model.Y(), model.Z())) != CV_INSITU_OK ||
      cv_insitu_set_field(insitu, "conc", CV_INSITU_POINTS, model.GetConcentration(),
        model.NumberOfPoints()) != CV_INSITU_OK))
  {
    std::fprintf(stderr, "cvplume: rank %d: %s\n", rank, cv_insitu_last_error());
    cv_insitu_finalize(&insitu);
  }
  // A second field for the web page's field choice: the height of each point (wrapped too).
  if (insitu && !options.Web.empty() &&
    cv_insitu_set_field(insitu, "height", CV_INSITU_POINTS, model.Z(), model.NumberOfPoints()) !=
      CV_INSITU_OK)
  {
    std::fprintf(stderr, "cvplume: rank %d: %s\n", rank, cv_insitu_last_error());
  }
  std::vector<Change> changes;
  // The transfer function's entries and the frame interval, as they start out.
  std::vector<std::pair<std::string, double>> view = { { "web_opacity_scale", 1.0 },
    { "web_tf_preset", 0.0 }, { "web_every", 10.0 } };
  if (insitu)
  {
    Steer(insitu, model, 0, rank, changes);
    RecordViewChanges(insitu, 0, changes, view);
  }

  double simulated = 0.0, simulationSeconds = 0.0;
  int failures = 0;
  std::vector<std::pair<long long, double>> frames;
  const double start = Now();
  for (long long step = 1; step <= options.Steps; ++step)
  {
    const double before = Now();
    simulated += model.Step();
    simulationSeconds += Now() - before;
    // --- 3. execute: visualise (when the scripts want this step) and steer -------------
    if (insitu)
    {
      if (cv_insitu_execute(insitu, step, simulated) != CV_INSITU_OK)
      {
        ++failures;
        if (rank == 0)
          std::fprintf(stderr, "cvplume: step %lld: %s\n", step, cv_insitu_last_error());
      }
      long long processed = 0;
      double last = 0.0;
      cv_insitu_get_statistics(insitu, nullptr, &processed, nullptr, &last);
      if (processed > static_cast<long long>(frames.size()))
      {
        frames.emplace_back(step, last); // a step Catalyst ran its pipelines on, and its cost
      }
      Steer(insitu, model, step, rank, changes);
      RecordViewChanges(insitu, step, changes, view);
      if (step == options.DumpStep)
      {
        const std::string name = ranks == 1 ? options.Dump
                                            : options.Dump.substr(0, options.Dump.rfind(".vts")) +
            "_" + std::to_string(rank) + ".vts";
        if (cv_insitu_write_block(insitu, name.c_str()) != CV_INSITU_OK)
          std::fprintf(stderr, "cvplume: %s\n", cv_insitu_last_error());
      }
    }
  }
  const double wall = Now() - start;
  const double peak = model.GlobalMaximum();

  long long executed = 0, processed = 0;
  double insituSeconds = 0.0;
  if (insitu)
  {
    cv_insitu_get_statistics(insitu, &executed, &processed, &insituSeconds, nullptr);
    // --- 4. finalise -------------------------------------------------------------------
    if (cv_insitu_finalize(&insitu) != CV_INSITU_OK && rank == 0)
      std::fprintf(stderr, "cvplume: %s\n", cv_insitu_last_error());
  }
  // The slowest rank's times are the run's.
  double times[2] = { simulationSeconds, insituSeconds };
  MPI_Allreduce(MPI_IN_PLACE, times, 2, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  if (rank == 0)
  {
    const double perStep = options.Steps > 0 ? times[1] / options.Steps : 0.0;
    const double perFrame = processed > 0 ? times[1] / processed : 0.0;
    std::printf("cvplume summary: %d rank(s), grid %d x %d x %d\n", ranks,
      options.Settings.Dimensions[0], options.Settings.Dimensions[1],
      options.Settings.Dimensions[2]);
    std::printf(
      "  steps %lld, simulated time %.1f s, wall time %.3f s\n", options.Steps, simulated, wall);
    std::printf("  simulation %.3f s (%.2f ms per step)\n", times[0],
      options.Steps > 0 ? 1000.0 * times[0] / options.Steps : 0.0);
    std::printf("  in situ %.3f s: %.2f ms per step; Catalyst ran on %lld step(s) (the first "
                "imports its scripts), %.1f ms each\n",
      times[1], 1000.0 * perStep, processed, 1000.0 * perFrame);
    std::printf("  peak concentration %.4f, in-situ failures %d\n", peak, failures);
    if (!options.Summary.empty())
    {
      std::ofstream json(options.Summary);
      json << "{\"ranks\": " << ranks << ", \"steps\": " << options.Steps
           << ", \"simulated_time_s\": " << simulated << ", \"wall_s\": " << wall
           << ", \"simulation_s\": " << times[0] << ", \"insitu_s\": " << times[1]
           << ", \"insitu_steps\": " << executed << ", \"catalyst_steps\": " << processed
           << ", \"insitu_s_per_step\": " << perStep
           << ", \"insitu_s_per_catalyst_step\": " << perFrame
           << ", \"peak_concentration\": " << peak << ", \"failures\": " << failures
           << ", \"catalyst_step_s\": [";
      for (std::size_t n = 0; n < frames.size(); ++n)
      {
        json << (n ? ", " : "") << "[" << frames[n].first << ", " << frames[n].second << "]";
      }
      json << "], \"steering_changes\": [";
      for (std::size_t n = 0; n < changes.size(); ++n)
      {
        json << (n ? ", " : "") << "[" << changes[n].Step << ", \"" << changes[n].Name << "\", "
             << changes[n].Value << "]";
      }
      json << "]}\n";
    }
  }
  MPI_Finalize();
  return failures == 0 ? 0 : 1;
}
