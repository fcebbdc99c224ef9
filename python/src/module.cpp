// The extension module boundlod._boundlod: the types and the C++ entry points that
// boundlod/__init__.py wraps (python/; docs/python.md).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <cstddef>

#include "boundlod/error.h"
#include "boundlod/mesh.h"
#include "boundlod/simplify.h"
#include "chunked.h"
#include "functions.h"
#include "library_glue.h"

namespace py = pybind11;
using namespace boundlod;
using namespace boundlod::python;

namespace {

MeshInput mesh_input(py::object vertices, py::object faces, py::object uvs, py::object uv_faces, py::object colors,
                     py::object color_faces) {
  return {std::move(vertices), std::move(faces),  std::move(uvs),
          std::move(uv_faces), std::move(colors), std::move(color_faces)};
}

ErrorLimit error_limit(py::object e) {
  if (e.is_none()) return {};
  const auto t = e.cast<std::pair<double, bool>>();
  return {t.first, t.second};
}

std::string float_text(double v) { return py::repr(py::float_(v)).cast<std::string>(); }

std::string shape_text(const py::object& a) {
  return a.is_none() ? "None" : py::str(a.attr("shape")).cast<std::string>();
}

void bind_types(py::module_& m) {
  py::class_<MeshObject>(m, "Mesh", "A triangle mesh as numpy arrays (read-only views; np.array(x) copies).")
      .def_readonly("vertices", &MeshObject::vertices, "(n, 3) float64 positions")
      .def_readonly("faces", &MeshObject::faces,
                    "(m, 3) uint32 indices into vertices, counter-clockwise seen from outside")
      .def_readonly("uvs", &MeshObject::uvs, "(k, 2) float64 texture coordinates, or None")
      .def_readonly("uv_faces", &MeshObject::uv_faces, "(m, 3) uint32 indices into uvs per corner, or None")
      .def_readonly("colors", &MeshObject::colors, "(k, 4) float64 per-corner values (RGBA), or None")
      .def_readonly("color_faces", &MeshObject::color_faces, "(m, 3) uint32 indices into colors per corner, or None")
      .def("__repr__", [](const MeshObject& s) {
        return "boundlod.Mesh(vertices " + shape_text(s.vertices) + ", faces " + shape_text(s.faces) + ")";
      });

  py::class_<LevelObject, MeshObject>(m, "Level", "One LOD and what is proved about it.")
      .def_readonly("triangles", &LevelObject::triangles, "triangles of this LOD")
      .def_readonly("steps", &LevelObject::steps, "collapses of the progressive mesh this LOD is made of")
      .def_readonly("bound", &LevelObject::bound,
                    "proven upper bound of the two-sided Hausdorff distance to the input, valid for these float64 "
                    "arrays and for any float32 file of them (the rounding is included)")
      .def_readonly("mapping_bound", &LevelObject::mapping_bound,
                    "the successive-mapping bound of the float64 arrays alone (<= bound)")
      .def_readonly("certified_bound", &LevelObject::certified_bound,
                    "the certified bound of the library's certification (NaN until it is available)")
      .def_readonly("texture_bound", &LevelObject::texture_bound, "bound of the texture deviation with UVs, else None")
      .def_readonly("index", &LevelObject::index, "level of a chain (0: the input), else None")
      .def_readonly("bound_relative", &LevelObject::bound_relative, "chain: bound / the input's bbox diagonal")
      .def_readonly("switch_distance", &LevelObject::switch_distance,
                    "chain: use this level from this eye-to-sphere-centre distance on (bound <= pixels)")
      .def_readonly("screen_coverage", &LevelObject::screen_coverage,
                    "chain: fraction of the viewport height the bounding sphere covers at switch_distance")
      .def("__repr__", [](const LevelObject& s) {
        return "boundlod.Level(triangles=" + std::to_string(s.triangles) + ", steps=" + std::to_string(s.steps) +
               ", bound=" + float_text(s.bound) + ")";
      });

  py::class_<PmObject>(m, "ProgressiveMesh",
                       "The whole continuum of LODs: the base mesh and every collapse with its bound (§3.1).")
      .def_property_readonly(
          "bounds",
          [](const PmObject& p) {
            const auto& c = p.data->pm.collapses;
            const auto* first = reinterpret_cast<const char*>(c.data()) + offsetof(CollapseRecord, bound);
            return view(reinterpret_cast<const double*>(c.empty() ? nullptr : first), c.size(), 1,
                        sizeof(CollapseRecord), p.data)
                .attr("reshape")(-1);
          },
          "(k,) float64: the guaranteed bound after collapse 1, 2, … k (non-decreasing; no float32 rounding)")
      .def_property_readonly(
          "triangle_counts",
          [](const PmObject& p) {
            const auto& t = p.data->pm.triangles_after;
            return view(t.data(), t.size(), 1, sizeof(uint32_t), p.data).attr("reshape")(-1);
          },
          "(k + 1,) uint32: triangles after 0, 1, … k collapses")
      .def_property_readonly("base_triangles", [](const PmObject& p) { return p.data->pm.triangles_after.front(); })
      .def_property_readonly("name", [](const PmObject& p) { return p.data->name; })
      .def_property_readonly(
          "transform",
          [](const PmObject& p) { return view(p.data->transform.data(), 4, 4, 4 * sizeof(double), p.data).attr("T"); },
          "4x4 part-to-scene matrix (from a .blpm; identity otherwise); vertices and bounds are in the part's "
          "coordinates")
      .def("__len__", [](const PmObject& p) { return p.data->pm.collapses.size(); })
      .def("__repr__",
           [](const PmObject& p) {
             return "boundlod.ProgressiveMesh(" + std::to_string(p.data->pm.triangles_after.front()) + " -> " +
                    std::to_string(p.data->pm.triangles_after.back()) + " triangles in " +
                    std::to_string(p.data->pm.collapses.size()) + " collapses)";
           })
      .def(
          "_extract",
          [](const PmObject& p, long long triangles, py::object error) {
            return extract_level(p, triangles, error_limit(error));
          },
          py::kw_only(), py::arg("triangles"), py::arg("error"))
      .def("_save", &save_pm_file, py::arg("path"));

  py::class_<ResultObject, LevelObject>(m, "Result", "What simplify() reached and proved.")
      .def_readonly("stop_reason", &ResultObject::stop_reason,
                    "'target_triangles', 'error_limit' (the next collapse would exceed it) or 'nothing_collapsible'")
      .def_readonly("input_triangles", &ResultObject::input_triangles)
      .def_readonly("collapses", &ResultObject::collapses,
                    "edge collapses among the steps (steps - components_removed)")
      .def_readonly("components_removed", &ResultObject::components_removed,
                    "connected components that vanished whole among the steps (0 with keep_components)")
      .def_readonly("evaluations", &ResultObject::evaluations, "collapse evaluations (the work done)")
      .def_readonly("seconds", &ResultObject::seconds, "time of the library call")
      .def_readonly("pm", &ResultObject::pm, "the progressive mesh: every LOD down to where the run stopped")
      .def("__repr__", [](const ResultObject& s) {
        return "boundlod.Result(" + std::to_string(s.input_triangles) + " -> " + std::to_string(s.triangles) +
               " triangles, bound=" + float_text(s.bound) + ", stop_reason='" + s.stop_reason + "')";
      });

  py::class_<ChainObject>(m, "LodChain", "LOD levels with guaranteed bounds and switching distances (§7.2).")
      .def_readonly("levels", &ChainObject::levels, "list of Level, finest (the input) first")
      .def_readonly("pm", &ChainObject::pm)
      .def_property_readonly("bbox_diagonal", [](const ChainObject& c) { return c.chain->bbox_diagonal; })
      .def_property_readonly("input_triangles", [](const ChainObject& c) { return c.chain->input_triangles; })
      .def_property_readonly("total_triangles", [](const ChainObject& c) { return total_triangles(*c.chain); })
      .def_property_readonly("sphere_center",
                             [](const ChainObject& c) {
                               const Vec3& p = c.chain->sphere.center;
                               return py::make_tuple(p.x, p.y, p.z);
                             })
      .def_property_readonly("sphere_radius", [](const ChainObject& c) { return c.chain->sphere.radius; })
      .def_property_readonly(
          "continuum",
          [](const ChainObject& c) {
            py::list out;
            for (const auto& [t, b] : c.chain->continuum) out.append(py::make_tuple(t, b));
            return out;
          },
          "[(triangles, bound)] sampled along the whole continuum (no rounding added), for plots")
      .def("_save_glb", &save_chain_glb, py::arg("path"))
      .def("__len__", [](const ChainObject& c) { return c.chain->levels.size(); })
      .def("__repr__", [](const ChainObject& c) {
        return "boundlod.LodChain(" + std::to_string(c.chain->levels.size()) + " levels, " +
               std::to_string(c.chain->input_triangles) + " input triangles)";
      });
}

// The chunk pipeline (chunked.h; boundlod/distributed.py wraps it).
void bind_chunked(py::module_& m) {
  m.def("_chunk_file", &chunk_file, py::arg("input"), py::arg("output_dir"), py::kw_only(), py::arg("memory_budget"),
        py::arg("max_chunk_triangles"));
  m.def("_run_chunk_task_file", &run_chunk_task_file, py::arg("path"));
  m.def(
      "_simplify_chunked",
      [](const std::string& chunk_dir, const std::string& work_dir, const std::string& output, long long triangles,
         py::object error, bool certify, bool keep_components, int threads, uint64_t memory_budget,
         uint64_t core_triangles, const std::string& order, py::object run_task_files) {
        const ChunkedArgs a{.triangles = triangles,
                            .error = error_limit(error),
                            .certify = certify,
                            .keep_components = keep_components,
                            .threads = threads,
                            .memory_budget = memory_budget,
                            .core_triangles = core_triangles,
                            .order = order};
        return simplify_chunked(chunk_dir, work_dir, output, a, std::move(run_task_files));
      },
      py::arg("chunk_dir"), py::arg("work_dir"), py::arg("output"), py::kw_only(), py::arg("triangles"),
      py::arg("error"), py::arg("certify"), py::arg("keep_components"), py::arg("threads"), py::arg("memory_budget"),
      py::arg("core_triangles"), py::arg("order"), py::arg("run_task_files"));
}

void bind_functions(py::module_& m) {
  m.def(
      "_simplify",
      [](py::object v, py::object f, py::object uvs, py::object uv_faces, py::object colors, py::object color_faces,
         long long triangles, double ratio, py::object error, std::string strategy, bool box_height,
         bool keep_components, int threads) {
        SimplifyArgs a{.triangles = triangles,
                       .ratio = ratio,
                       .error = error_limit(error),
                       .strategy = std::move(strategy),
                       .box_height = box_height,
                       .keep_components = keep_components,
                       .threads = threads};
        return simplify_arrays(mesh_input(v, f, uvs, uv_faces, colors, color_faces), a);
      },
      py::arg("vertices"), py::arg("faces"), py::kw_only(), py::arg("uvs"), py::arg("uv_faces"), py::arg("colors"),
      py::arg("color_faces"), py::arg("triangles"), py::arg("ratio"), py::arg("error"), py::arg("strategy"),
      py::arg("box_height"), py::arg("keep_components"), py::arg("threads"));
  m.def(
      "_lod_chain",
      [](py::object v, py::object f, py::object uvs, py::object uv_faces, py::object colors, py::object color_faces,
         unsigned levels, unsigned min_triangles, std::vector<py::object> errors, double pixels, double fov,
         double height, int threads) {
        ChainArgs a;
        a.levels = levels, a.min_triangles = min_triangles;
        for (const py::object& e : errors) a.errors.push_back(error_limit(e));
        a.pixels = pixels, a.fov_degrees = fov, a.height_pixels = height, a.threads = threads;
        return lod_chain_arrays(mesh_input(v, f, uvs, uv_faces, colors, color_faces), a);
      },
      py::arg("vertices"), py::arg("faces"), py::kw_only(), py::arg("uvs"), py::arg("uv_faces"), py::arg("colors"),
      py::arg("color_faces"), py::arg("levels"), py::arg("min_triangles"), py::arg("errors"), py::arg("pixels"),
      py::arg("fov_degrees"), py::arg("height_pixels"), py::arg("threads"));
  m.def(
      "_measure",
      [](py::object va, py::object fa, py::object vb, py::object fb, size_t samples, uint64_t seed, int threads) {
        return measure_arrays({va, fa}, {vb, fb}, samples, seed, threads);
      },
      py::arg("va"), py::arg("fa"), py::arg("vb"), py::arg("fb"), py::kw_only(), py::arg("samples"), py::arg("seed"),
      py::arg("threads"));
  m.def(
      "_certify",
      [](py::object va, py::object fa, py::object vb, py::object fb, double tolerance) {
        return certify_arrays({va, fa}, {vb, fb}, tolerance);
      },
      py::arg("va"), py::arg("fa"), py::arg("vb"), py::arg("fb"), py::kw_only(), py::arg("tolerance"));
  m.def("_read", &read_file, py::arg("path"), py::kw_only(), py::arg("weld"));
  m.def(
      "_write",
      [](const std::string& path, py::object v, py::object f, py::object uvs, py::object uv_faces) {
        return write_file(path, mesh_input(v, f, uvs, uv_faces, py::none(), py::none()));
      },
      py::arg("path"), py::arg("vertices"), py::arg("faces"), py::kw_only(), py::arg("uvs"), py::arg("uv_faces"));
  m.def("_load_pm", &load_pm_file, py::arg("path"), py::kw_only(), py::arg("part"));
  m.def(
      "_transform_stretch", [](const std::array<double, 16>& column_major) { return transform_stretch(column_major); },
      py::arg("column_major"));
  m.def("_stretched", &stretched, py::arg("stretch"), py::arg("distance"));
  bind_chunked(m);
}

}  // namespace

PYBIND11_MODULE(_boundlod, m) {
  m.doc() = "boundlod's C++ core; use the `boundlod` package (boundlod/__init__.py), which documents it.";
  // Bad input files name the file, the place and the reason (boundlod/error.h).
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const UsageError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const glue::NotImplemented& e) {
      PyErr_SetString(PyExc_NotImplementedError, e.what());
    } catch (const Cancelled& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });
  bind_types(m);
  bind_functions(m);
}
