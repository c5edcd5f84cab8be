// factstudio._core: the studio library under the Python package (python/factstudio/). It
// keeps to what C++ must do, computing, with the GIL released: a scene is read as the
// command line reads it, and each result is the command line's own JSON report (the same
// functions make both, so the two cannot disagree), or pixels as a numpy array. The package
// turns the reports into typed results with numpy arrays (python/factstudio/__init__.py).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>

#include "app/model/model_json.h"
#include "app/model/motions.h"
#include "app/output/export.h"
#include "app/output/figures.h"
#include "app/output/render_jobs.h"
#include "app/output/report.h"
#include "app/output/workspace_report.h"
#include "app/scene/scene.h"
#include "app/studies/fit.h"
#include "app/studies/study.h"
#include "app/studies/sweep.h"
#include "app/studies/tolerance.h"
#include "app/scene/units.h"
#include "app/web/live_robot.h"
#include "fact/analysis.h"
#include "fact/point_twist.h"
#include "render/png.h"

namespace py = pybind11;

namespace {

// A JSON value as Python objects, without a round trip through text.
py::object toPython(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list l(j.size());
      for (std::size_t k = 0; k < j.size(); ++k) l[k] = toPython(j[k]);
      return std::move(l);
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = toPython(it.value());
      return std::move(d);
    }
    default: return py::none();
  }
}

std::vector<app::SceneOverride> overridesOf(const std::vector<std::string>& sets) {
  std::vector<app::SceneOverride> out;
  for (const std::string& s : sets) out.push_back(app::parseSceneOverride(s));
  return out;
}

// A scene read once, its linear analysis, and (made when first asked for) the live robot a
// warm-started solve continues from. One scene serves one thread at a time.
class PyScene {
 public:
  explicit PyScene(app::Scene scene) : scene_(std::move(scene)), analysis_(fact::analyze(scene_.mechanism)) {}

  const app::Scene& scene() const { return scene_; }

  std::string analyzeJson(const std::string& model, const std::string& activeLegs, int segments, const std::string& pastLimitPoints) {
    const std::lock_guard<std::mutex> lock(mutex_);
    app::ModelOptions options = scene_.model;
    app::ModelOverride o{model, activeLegs, segments, pastLimitPoints};
    o.applyTo(options);
    const app::SceneMotions motions = app::computeMotions(scene_, analysis_, options);
    app::Scene asRun = scene_;
    asRun.model = options;
    return app::jsonText(app::analysisJson(asRun, analysis_, motions));
  }

  std::string actuatorsJson() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return live().describe().dump();
  }

  nlohmann::json solve(const std::vector<double>& values, const std::string& model) {
    const std::lock_guard<std::mutex> lock(mutex_);
    return live().solve(nlohmann::json{{"values", values}, {"model", model}});
  }

  std::string modelJson() const { return app::modelJson(scene_); }

  // `factstudio loads SCENE --twist T [--pressures [--max-pressure P]] [--model M] --json`.
  std::string loadsFor(const std::array<double, 6>& t, bool pressures, double maxPressure, const std::string& model) const {
    app::Scene scene = scene_;
    app::ModelOverride{model, "", 0, ""}.applyTo(scene.model);
    const double L = scene.units.metresPerLength;
    const fact::Twist desired(fact::Vec3(t[0], t[1], t[2]), fact::Vec3(t[3], t[4], t[5]) * L);
    if (analysis_.afs.loads.empty()) throw app::UnitError("the scene has no active loads with a defined motion, so no twist can be driven");
    const bool large = scene.model.model == app::MotionModel::Large;
    const std::optional<double> pmax = maxPressure > 0 ? std::optional<double>(scene.units.toSi(maxPressure, app::Dimension::Pressure)) : std::nullopt;
    app::Json r;
    if (pressures) {
      r = app::pressuresJson(scene, analysis_, desired, pmax);
    } else {
      r = app::loadsJson(scene, analysis_, desired, fact::solveLoads(analysis_.afs, desired));
    }
    if (large) r["large"] = app::largeLoadsJson(scene, analysis_, desired, pressures, pmax);
    return app::jsonText(r);
  }

  // The paper's three-point script on points in the scene's length unit, reported at the
  // scene's reference point and axis plane.
  std::string pointsTwist(const std::array<std::array<double, 3>, 3>& before, const std::array<std::array<double, 3>, 3>& after) const {
    const double L = scene_.units.metresPerLength;
    fact::StagePoints b, a;
    for (std::size_t k = 0; k < 3; ++k) {
      b[k] = fact::Vec3(before[k][0], before[k][1], before[k][2]) * L;
      a[k] = fact::Vec3(after[k][0], after[k][1], after[k][2]) * L;
    }
    for (const fact::StagePoints* pts : {&b, &a}) {
      try {
        fact::frameFromPoints(*pts);
      } catch (const std::invalid_argument& e) {
        throw app::UnitError(std::string(pts == &b ? "before" : "after") + ": " + e.what());
      }
    }
    return app::jsonText(app::pointsTwistJson(b, a, scene_.units, scene_.mechanism.referencePoint, scene_.axisPlane));
  }

  // The view drawn as `factstudio render` draws it: sRGB on white, row-major RGB.
  std::vector<std::uint8_t> render(const std::string& viewName, const app::RenderOptions& ro, int& width, int& height) const {
    const app::ViewSpec view = viewName.empty() ? app::viewsOf(scene_).front() : app::findView(scene_, viewName);
    const render::RenderSettings rs = app::settingsFor(view, ro);
    const geometry::Figure figure = app::figureFor(scene_, analysis_, view);
    const render::Image img = app::renderFigure(scene_, view, figure, rs, ro.renderer == "raster", app::progressPrinter("render " + view.name, ro.quiet));
    width = img.width(), height = img.height();
    return render::srgbOverWhite(img);
  }

  // `factstudio workspace SCENE --format jsonl --no-figure`: the summary, and the rows.
  std::pair<std::string, std::vector<std::string>> workspace(const std::vector<std::string>& actuate, long samples, int grid, bool corners,
                                                              const std::optional<std::array<double, 3>>& point, double alpha, const std::string& model,
                                                              int threads, bool quiet) const {
    app::Scene scene = scene_;
    app::ModelOverride{model, "", 0, ""}.applyTo(scene.model);
    app::WorkspaceOptions wo;
    wo.axes = app::workspaceAxes(scene, actuate);
    if (samples > 0 && grid > 0) throw app::UnitError("workspace: give samples or grid, not both");
    if (grid == 1 || grid < 0) throw app::UnitError("grid: at least 2 levels per axis (its two bounds)");
    if (samples < 0) throw app::UnitError("samples: at least one sample");
    wo.grid = grid, wo.corners = corners;
    wo.samples = grid > 0 ? 0 : (samples > 0 ? static_cast<std::size_t>(samples) : 4096);
    wo.point = point ? fact::Vec3((*point)[0], (*point)[1], (*point)[2]) * scene.units.metresPerLength : scene.mechanism.referencePoint;
    const app::Workspace w(scene, analysis_, scene.model, wo);
    const app::Json run = app::workspaceRun(scene, w, scene.model, "jsonl");
    app::WorkspaceSummary summary(run);
    std::vector<std::string> rows;
    app::solveWorkspaceBlocks(w, 0, w.blocks(), threads, quiet, [&](const std::vector<app::WorkspaceSample>& block) {
      for (const app::WorkspaceSample& s : block) {
        rows.push_back(app::workspaceRow(run, scene.units, s));
        summary.add(rows.back());
      }
    });
    return {app::jsonText(summary.finish(alpha > 0 ? std::optional<double>(alpha) : std::nullopt)), rows};
  }

  void exportGltf(const std::string& path, const std::string& viewName) const {
    const app::ViewSpec view = viewName.empty() ? app::viewsOf(scene_).front() : app::findView(scene_, viewName);
    app::exportView(scene_, analysis_, view, path);
  }

 private:
  app::LiveRobot& live() {
    if (!live_) live_ = std::make_unique<app::LiveRobot>(scene_);
    return *live_;
  }
  app::Scene scene_;
  fact::Analysis analysis_;
  std::unique_ptr<app::LiveRobot> live_;
  std::mutex mutex_;
};

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "FACT Studio's C++ core. Use the factstudio package, which wraps it.";
  static py::exception<app::SceneError> sceneError(m, "SceneError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const app::SceneError& e) {
      py::object err = py::reinterpret_borrow<py::object>(sceneError.ptr())(e.what());
      err.attr("file") = e.where().file;
      err.attr("line") = e.where().line;
      err.attr("column") = e.where().column;
      err.attr("field") = e.field();
      err.attr("message") = e.message();
      PyErr_SetObject(sceneError.ptr(), err.ptr());
    } catch (const app::UnitError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const fact::MechanismError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const render::ImageError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const nlohmann::json::exception& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  py::class_<PyScene, std::shared_ptr<PyScene>>(m, "Scene")
      .def_property_readonly("name", [](const PyScene& s) { return s.scene().name; })
      .def_property_readonly("path", [](const PyScene& s) { return s.scene().path; })
      .def_property_readonly("views", [](const PyScene& s) {
        std::vector<std::string> names;
        for (const app::ViewSpec& v : app::viewsOf(s.scene())) names.push_back(v.name);
        return names;
      })
      .def_property_readonly("constraints", [](const PyScene& s) {
        std::vector<std::string> names;
        for (const fact::Constraint& c : s.scene().mechanism.constraints) names.push_back(c.name);
        return names;
      })
      .def("_units", [](const PyScene& s) { return app::unitsJson(s.scene().units).dump(); })
      .def("_analyze", &PyScene::analyzeJson, py::arg("model"), py::arg("active_legs"), py::arg("segments"), py::arg("past_limit_points"),
           py::call_guard<py::gil_scoped_release>())
      .def("_actuators", &PyScene::actuatorsJson, py::call_guard<py::gil_scoped_release>())
      .def("_solve",
           [](PyScene& s, const std::vector<double>& values, const std::string& model) {
             nlohmann::json r;
             {
               py::gil_scoped_release release;
               r = s.solve(values, model);
             }
             return toPython(r);
           })
      .def("_model_json", &PyScene::modelJson)
      .def("_loads", &PyScene::loadsFor, py::call_guard<py::gil_scoped_release>())
      .def("_points_twist", &PyScene::pointsTwist)
      .def("_render",
           [](const PyScene& s, const std::string& view, const std::string& size, int spp, double noise, int threads, unsigned seed, const std::string& renderer,
              bool quiet) {
             app::RenderOptions ro;
             ro.size = size, ro.spp = spp, ro.threads = threads, ro.seed = seed, ro.renderer = renderer, ro.quiet = quiet;
             if (noise >= 0) ro.noise = noise;  // else the command line's default
             int w = 0, h = 0;
             std::vector<std::uint8_t> rgb;
             {
               py::gil_scoped_release release;
               rgb = s.render(view, ro, w, h);
             }
             py::array_t<std::uint8_t> out({h, w, 3});
             std::copy(rgb.begin(), rgb.end(), out.mutable_data());
             return out;
           })
      .def("_export_gltf", &PyScene::exportGltf, py::call_guard<py::gil_scoped_release>())
      .def("_workspace", &PyScene::workspace, py::call_guard<py::gil_scoped_release>());

  m.def(
      "_tolerance",
      [](const std::string& path, const std::vector<std::string>& sets, const std::string& model, const std::string& activeLegs, int segments,
         const std::string& pastLimitPoints, const std::vector<std::string>& tolerances, std::size_t samples, std::uint64_t seed, const std::string& distribution,
         int threads, bool quiet) {
        py::gil_scoped_release release;
        app::ToleranceOptions o;
        std::vector<std::string> studied;
        for (const std::string& t : tolerances) {
          o.specs.push_back(app::parseTolerance(t));
          studied.push_back(o.specs.back().pattern);
        }
        if (samples == 0) throw app::UnitError("samples: expected at least 1");
        o.samples = samples, o.seed = seed, o.distribution = distribution, o.threads = threads, o.quiet = quiet;
        if (distribution != "uniform" && distribution != "normal") throw app::UnitError("distribution: expected 'uniform' or 'normal'");
        const app::Study study(path, overridesOf(sets), app::ModelOverride{model, activeLegs, segments, pastLimitPoints}, studied);
        const app::ToleranceStudy tolerance(study, o);
        const std::vector<std::string> lines = tolerance.sampleLines(0, samples);
        const std::string report = app::jsonText(app::toleranceReport(tolerance.runDescription(), lines));
        return std::make_tuple(report, lines, app::toleranceQuantities());
      },
      py::arg("path"), py::arg("sets"), py::arg("model"), py::arg("active_legs"), py::arg("segments"), py::arg("past_limit_points"), py::arg("tolerances"),
      py::arg("samples"), py::arg("seed"), py::arg("distribution"), py::arg("threads"), py::arg("quiet"));
  m.def(
      "_write_png",
      [](py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast> rgb, const std::string& path) {
        if (rgb.ndim() != 3 || rgb.shape(2) != 3) throw app::UnitError("an image is an (H, W, 3) array of bytes");
        render::Png png;
        png.width = static_cast<int>(rgb.shape(1)), png.height = static_cast<int>(rgb.shape(0));
        const std::uint8_t* p = rgb.data();
        png.rgba.reserve(static_cast<std::size_t>(png.width) * png.height * 4);
        for (py::ssize_t i = 0; i < rgb.shape(0) * rgb.shape(1); ++i) png.rgba.insert(png.rgba.end(), {p[3 * i], p[3 * i + 1], p[3 * i + 2], 255});
        py::gil_scoped_release release;
        render::writePng(png, path);  // whole or not at all, never through a link
      },
      py::arg("rgb"), py::arg("path"));
  m.def(
      "_fit",
      [](const std::string& path, const std::vector<std::string>& sets, const std::string& model, const std::string& activeLegs, int segments,
         const std::string& pastLimitPoints, const std::vector<std::string>& free, const std::vector<std::string>& measured, double noise, int threads,
         bool quiet) {
        py::gil_scoped_release release;
        app::FitOptions o;
        o.free = free, o.measured = measured, o.threads = threads, o.quiet = quiet;
        if (noise > 0) o.noise = noise;
        const app::Study study(path, overridesOf(sets), app::ModelOverride{model, activeLegs, segments, pastLimitPoints}, free);
        const app::SceneFit fit(study, o);
        std::string scene;
        const std::string report = app::jsonText(fit.run(&scene));
        return std::make_pair(report, scene);
      },
      py::arg("path"), py::arg("sets"), py::arg("model"), py::arg("active_legs"), py::arg("segments"), py::arg("past_limit_points"), py::arg("free"),
      py::arg("measured"), py::arg("noise"), py::arg("threads"), py::arg("quiet"));
  m.def(
      "_sweep",
      [](const std::string& path, const std::vector<std::string>& sets, const std::string& model, const std::string& activeLegs, int segments,
         const std::string& pastLimitPoints, std::size_t random, std::uint64_t seed, int threads, bool quiet) {
        py::gil_scoped_release release;
        app::SweepOptions o;
        o.random = random, o.seed = seed, o.threads = threads, o.quiet = quiet, o.format = "jsonl";
        std::vector<app::SceneOverride> fixed;
        for (const std::string& s : sets)
          if (app::isRange(app::parseSceneOverride(s).value)) o.factors.push_back(app::parseSweepFactor(s, random > 0));
          else fixed.push_back(app::parseSceneOverride(s));
        const app::Study study(path, fixed, app::ModelOverride{model, activeLegs, segments, pastLimitPoints});
        const app::Sweep sweep(study, o);
        return sweep.rows(0, sweep.size());
      },
      py::arg("path"), py::arg("sets"), py::arg("model"), py::arg("active_legs"), py::arg("segments"), py::arg("past_limit_points"), py::arg("random"),
      py::arg("seed"), py::arg("threads"), py::arg("quiet"));
  // The library holds SI; a scene's units are only how it reads and reports numbers, so SI
  // results are the scene with SI as its units.
  const auto inUnits = [](app::Scene scene, bool si) {
    if (si) scene.units = app::UnitSystem::make("m", "N", "Pa");
    return std::make_shared<PyScene>(std::move(scene));
  };
  m.def(
      "load",
      [inUnits](const std::string& path, const std::vector<std::string>& sets, bool si) {
        py::gil_scoped_release release;
        return inUnits(app::loadScene(path, overridesOf(sets)), si);
      },
      py::arg("path"), py::arg("sets"), py::arg("si"));
  m.def(
      "loads",
      [inUnits](const std::string& text, const std::string& name, const std::vector<std::string>& sets, bool si) {
        py::gil_scoped_release release;
        return inUnits(app::parseScene(text, name, overridesOf(sets)), si);
      },
      py::arg("text"), py::arg("name"), py::arg("sets"), py::arg("si"));
}
