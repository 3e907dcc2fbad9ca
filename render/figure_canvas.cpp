#include "render/figure_canvas.h"

#include <cstring>
#include <memory>

#include "render/mj_error_scope.h"
#include "render/png_writer.h"

namespace tiltwing {

namespace {

// mjr_makeContext needs a model (for fonts and sizes only here): an empty one from memory
UniqueMjModel emptyModel() {
  static const char kXml[] = "<mujoco model=\"figure\"/>";
  auto vfs = std::make_unique<mjVFS>();  // about 2 MB: never on the stack
  mj_defaultVFS(vfs.get());
  mj_makeEmptyFileVFS(vfs.get(), "figure.xml", sizeof(kXml));
  const int i = mj_findFileVFS(vfs.get(), "figure.xml");
  std::memcpy(vfs->filedata[i], kXml, sizeof(kXml));
  char err[512] = "";
  mjModel* m = mj_loadXML("figure.xml", vfs.get(), err, sizeof(err));
  mj_deleteVFS(vfs.get());
  if (!m) throw GlError(std::string("MuJoCo: cannot make the figure model: ") + err);
  return UniqueMjModel(m);
}

}  // namespace

FigureCanvas::FigureCanvas(const GlContext&, int width, int height, int font_scale)
    : width_(width), height_(height) {
  if (width < 16 || height < 16) throw GlError("FigureCanvas: size must be at least 16x16");
  MjErrorScope errors("FigureCanvas");
  model_ = emptyModel();
  model_->vis.global.offwidth = width;
  model_->vis.global.offheight = height;
  model_->vis.quality.offsamples = 4;  // smooth lines and text edges
  mjr_defaultContext(&con_);
  mjr_makeContext(model_.get(), &con_, font_scale);
  made_ = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN) throw GlError("MuJoCo: off-screen rendering is not available");
  rgb_.resize(static_cast<size_t>(width) * height * 3);
}

FigureCanvas::~FigureCanvas() {
  if (made_) mjr_freeContext(&con_);
}

void FigureCanvas::clear(float r, float g, float b) {
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  mjr_rectangle({0, 0, width_, height_}, r, g, b, 1);
}

void FigureCanvas::draw(const mjrRect& rect, mjvFigure* fig) { mjr_figure(rect, fig, &con_); }

void FigureCanvas::label(const mjrRect& rect, const std::string& text, bool big, float r, float g, float b) {
  mjr_label(rect, big ? mjFONT_BIG : mjFONT_NORMAL, text.c_str(), 0, 0, 0, 0, r, g, b, &con_);
}

int FigureCanvas::textWidth(const std::string& text) const {
  int w = 0;
  for (unsigned char c : text) w += con_.charWidth[c];
  return w;
}

void FigureCanvas::savePng(const std::string& path) {
  mjr_readPixels(rgb_.data(), nullptr, {0, 0, width_, height_}, &con_);
  writePng(path, rgb_.data(), width_, height_, true);
}

}  // namespace tiltwing
