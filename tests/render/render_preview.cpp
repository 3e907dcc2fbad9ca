// Developer tool (not a test): renders the synthetic flight, or a given plan.csv + sim.csv, to
// an MP4 and PNG stills so a person can look at them.
//   render_preview OUT_DIR [camera] [plan.csv sim.csv]
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "planner/plan_csv.h"
#include "render/figures.h"
#include "render/frame_composer.h"
#include "render/png_writer.h"
#include "render/video_renderer.h"
#include "sim/aircraft_loader.h"
#include "synthetic_flight.h"

using namespace tiltwing;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR [camera] [plan.csv sim.csv]\n", argv[0]);
    return 2;
  }
  const std::string out = argv[1];
  VideoSettings s;
  if (argc > 2) s.camera = argv[2];
  Plan plan = testing_flight::plan();
  FlightLog log = testing_flight::log(plan);
  if (argc > 4) {
    plan = readPlanCsv(argv[3]);
    log = readSimCsv(argv[4]);
  }
  const char* env = std::getenv("TILTWING_MODEL");  // another model file, e.g. one being edited
  UniqueMjModel model = loadModel(env ? env : std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml");
  s.max_duration_s = std::getenv("TILTWING_MAX_S") ? std::atof(std::getenv("TILTWING_MAX_S")) : 0;
  if (!std::getenv("TILTWING_FIGURES_ONLY")) {
    GlContext gl;
    FrameComposer fc(gl, model.get(), plan, log, s);
    std::vector<std::uint8_t> rgb(static_cast<size_t>(s.width) * s.height * 3);
    const int n = fc.frameCount();
    for (int k = 0; k < n; ++k) {
      fc.buildScene(k);
      if (k == 0 || k == n / 3 || k == 2 * n / 3 || k == n - 1) {
        fc.render();
        fc.readBottomUp(rgb.data());
        writePng(out + "/" + s.camera + "_" + std::to_string(k) + ".png", rgb.data(), s.width, s.height, true);
      }
    }
  }
  // figures, with made-up iteration records shaped like a converging tube program
  std::vector<IterationPoint> its = {{1, 1, 0.92, 2.5}, {1, 2, 0.61, 0.4}, {1, 3, 0.58, 0.01}, {2, 1, 0.575, 1e-4}};
  for (const auto& f : writeFigures(plan, its, log, out + "/figures")) std::printf("wrote %s\n", f.c_str());
  if (std::getenv("TILTWING_FIGURES_ONLY")) return 0;
  const VideoReport r = renderVideo(model.get(), plan, log, s, out + "/" + s.camera + ".mp4");
  std::printf("%d frames, %.1f s video at %gx, %.1f fps\n", r.frames, r.duration_s, r.speed, r.fps);
  return 0;
}
