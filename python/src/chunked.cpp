#include "chunked.h"

#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "boundlod/error.h"
#include "boundlod/io.h"
#include "chunk/chunk_task.h"
#include "chunk/chunker.h"
#include "chunk/pipeline.h"
#include "geom/round_up.h"
#include "io/readers.h"

namespace boundlod::python {
namespace {

// The manifest's bbox diagonal, as `simplify --memory` computes it for a percentage.
double manifest_diagonal(const std::filesystem::path& chunk_dir) {
  const std::filesystem::path file = chunk_dir / "manifest.json";
  const nlohmann::json j = nlohmann::json::parse(detail::load_source(file).bytes, nullptr, false);
  if (j.is_discarded() || !j.contains("bbox_min") || !j.contains("bbox_max"))
    throw InputError(file.string(), "", "not a chunk manifest");
  double sum = 0;
  for (int a = 0; a < 3; ++a) {
    const double d = j["bbox_max"][a].get<double>() - j["bbox_min"][a].get<double>();
    sum += d * d;
  }
  return std::sqrt(sum);
}

// The callable as PipelineOptions::run_task_files: called with the GIL (run_pipeline runs
// without it); a Python exception leaves as error_already_set, which pybind11 restores.
std::function<void(const std::vector<std::filesystem::path>&)> python_scheduler(py::object run) {
  if (run.is_none()) return {};
  auto shared = std::make_shared<py::object>(std::move(run));
  return [shared](const std::vector<std::filesystem::path>& files) {
    py::gil_scoped_acquire gil;
    py::list names;
    for (const auto& f : files) names.append(f.string());
    (*shared)(names);
  };
}

}  // namespace

py::dict chunk_file(const std::string& input, const std::string& output_dir, uint64_t memory_budget,
                    uint64_t max_chunk_triangles) {
  detail::ChunkReport r;
  {
    py::gil_scoped_release release;
    r = detail::chunk_mesh_file(input, output_dir,
                                {.memory_budget = memory_budget, .max_chunk_triangles = max_chunk_triangles});
  }
  py::dict d;
  d["triangles"] = r.triangles;
  d["listed_vertices"] = r.listed_vertices;
  d["grid"] = py::make_tuple(r.grid[0], r.grid[1], r.grid[2]);
  d["chunks"] = r.chunks;
  d["largest_chunk"] = r.largest_chunk;
  d["border_vertices"] = r.border_vertices;
  return d;
}

std::string run_chunk_task_file(const std::string& path) {
  py::gil_scoped_release release;
  return detail::record_json(detail::run_chunk_task(detail::read_task_file(path)));
}

std::string simplify_chunked(const std::string& chunk_dir, const std::string& work_dir, const std::string& output,
                             const ChunkedArgs& args, py::object run_task_files) {
  if (args.threads < 0) throw py::value_error("threads must be >= 0 (0: every core)");
  const Order order = args.order == "quadric"    ? Order::Quadric
                      : args.order == "estimate" ? Order::Estimate
                      : args.order == "bound"    ? Order::Bound
                                              : throw py::value_error("order must be 'bound', 'estimate' or 'quadric'");
  detail::PipelineOptions options{
      .target_triangles =
          args.triangles < 0 ? 0u : static_cast<uint32_t>(std::min<long long>(args.triangles, UINT32_MAX)),
      .max_error = std::numeric_limits<double>::infinity(),
      .certify = args.certify,
      .keep_components = args.keep_components,
      .threads = args.threads > 0 ? args.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())),
      .order = order,
      .core_triangles = args.core_triangles,
      .memory_budget = args.memory_budget,
      .run_task_files = python_scheduler(std::move(run_task_files))};
  py::gil_scoped_release release;
  if (args.error.value >= 0)
    options.max_error = args.error.percent ? args.error.value / 100 * manifest_diagonal(chunk_dir) : args.error.value;
  detail::PipelineReport r = detail::run_pipeline(chunk_dir, work_dir, options);
  OutputBatch batch;
  Scene scene;
  scene.parts.resize(1);
  scene.parts[0].name = "lod";
  scene.parts[0].mesh = std::move(r.mesh);
  const WriteReport written = write_scene(batch, output, scene);
  if (written.max_rounding > r.rounding) {  // the writer's own figure wins (as the CLI's)
    r.rounding = written.max_rounding;
    r.bound = std::min(r.certified_bound, geom::add_up(r.composed_bound, r.rounding));
  }
  r.mesh = std::move(scene.parts[0].mesh);
  std::string report = detail::pipeline_json(r);
  batch.commit();
  return report;
}

}  // namespace boundlod::python
