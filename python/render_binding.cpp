// tiltwing.render and tiltwing.figures: the video and figure stages of `tiltwing run`
// (render/video_renderer.h, render/figures.h) on a plan and a simulation made in Python.
#include <optional>
#include <string>

#include <pybind11/stl.h>

#include "eval/summary.h"
#include "python/bindings.h"
#include "python/handles.h"
#include "python/interruptible.h"
#include "python/json_to_python.h"
#include "render/figures.h"
#include "render/video_renderer.h"
#include "sim/aircraft_loader.h"

namespace tiltwing::python {

namespace py = pybind11;

namespace {

// the scenario's render section with the overrides given, validated as the CLI validates its options
VideoSettings videoSettings(const Scenario& sc, const SimResultHandle& flight, std::optional<int> width,
                            std::optional<int> height, std::optional<int> fps, std::optional<std::string> camera,
                            std::optional<double> speed, std::optional<double> max_duration_s, bool progress) {
  VideoSettings v = sc.render.video_settings;
  if (width) v.width = *width;
  if (height) v.height = *height;
  if (fps) v.fps = *fps;
  if (camera) v.camera = *camera;
  if (speed) v.speed = *speed;
  if (max_duration_s) v.max_duration_s = *max_duration_s;
  v.progress = progress;
  v.controller = flight.result.metrics.controller;
  validateVideoSettings(v);
  const SimLog& log = flight.result.log;
  const double flown = log.size() > 1 ? log.t.back() - log.t.front() : 0;
  checkVideoFrames(v, flown, speed ? "speed" : "render.speed");
  return v;
}

}  // namespace

void bindRender(py::module_& m) {
  m.def(
      "render",
      [](const Scenario& sc, const PlanHandle& plan, const SimResultHandle& flight, const std::string& path,
         std::optional<int> width, std::optional<int> height, std::optional<int> fps,
         std::optional<std::string> camera, std::optional<double> speed, std::optional<double> max_duration_s,
         bool progress) {
        const VideoSettings v =
            videoSettings(sc, flight, width, height, fps, camera, speed, max_duration_s, progress);
        const VideoReport r = runInterruptibleFor([&] {
          const UniqueMjModel model = loadModel(sc.aircraft);
          return renderVideo(model.get(), plan.plan, flight.result.log, v, path);
        });
        const nlohmann::json j = {{"path", r.path},
                                  {"frames", r.frames},
                                  {"duration_s", jsonNumber(r.duration_s)},
                                  {"playback_speed", jsonNumber(r.speed)},
                                  {"width", v.width},
                                  {"height", v.height},
                                  {"fps", v.fps},
                                  {"camera", v.camera},
                                  {"render_fps", jsonNumber(r.fps)},
                                  {"wall_s", jsonNumber(r.wall_s)}};
        return toPython(j);
      },
      py::arg("scenario"), py::arg("plan"), py::arg("result"), py::arg("path"), py::kw_only(),
      py::arg("width") = py::none(), py::arg("height") = py::none(), py::arg("fps") = py::none(),
      py::arg("camera") = py::none(), py::arg("speed") = py::none(), py::arg("max_duration_s") = py::none(),
      py::arg("progress") = false,
      "Renders the flight to an H.264 MP4 at `path` (the scenario's render section, overridable); returns a dict.");
  m.def(
      "figures",
      [](const Scenario& sc, const PlanHandle& plan, const SimResultHandle& flight, const std::string& folder) {
        return runInterruptibleFor([&] {
          return writeFigures(plan.plan, plan.iterations, flight.result.log, folder, sc.render.figure_settings);
        });
      },
      py::arg("scenario"), py::arg("plan"), py::arg("result"), py::arg("folder"),
      "Writes the PNG figures of `tiltwing run` into `folder`; returns the paths written.");
}

}  // namespace tiltwing::python
