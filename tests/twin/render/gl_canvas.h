#pragma once

// An off-screen canvas for the 2D painters (HUD, ST inset, speed trace): an empty model's
// mjrContext on the shared EGL context, filled with one colour, read back top-down as an
// Image; so a painter is tested alone, without a scene under it.

#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "twin/render/gl_context.h"
#include "twin/render/image.h"
#include "twin/render/overlay_frame.h"

namespace ddp::twin::render::testing {

class GlCanvas final {
 public:
  // a width x height off-screen buffer, filled with `fill`; font at MuJoCo's 100 %
  GlCanvas(GlContext& gl, int width, int height, const Rgba& fill = {0.0f, 0.0f, 0.0f, 1.0f})
      : gl_(gl), width_(width), height_(height), fill_(fill) {
    gl_.MakeCurrent();
    const std::string xml = "<mujoco><visual><global offwidth=\"" + std::to_string(width) +
                            "\" offheight=\"" + std::to_string(height) +
                            "\"/></visual><worldbody/></mujoco>";
    auto vfs = std::make_unique<mjVFS>();  // about 2 MB: not on the stack
    mj_defaultVFS(vfs.get());
    if (mj_makeEmptyFileVFS(vfs.get(), "canvas.xml", static_cast<int>(xml.size())) != 0) {
      throw std::runtime_error("GlCanvas: no room in the VFS");
    }
    std::memcpy(vfs->filedata[vfs->nfile - 1], xml.data(), xml.size());
    char error[500] = "";
    model_ = mj_loadXML("canvas.xml", vfs.get(), error, sizeof error);
    mj_deleteVFS(vfs.get());
    if (model_ == nullptr) throw std::runtime_error(std::string("GlCanvas: ") + error);
    mjr_defaultContext(&context_);
    mjr_makeContext(model_, &context_, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &context_);
    Fill();
  }
  ~GlCanvas() {
    gl_.MakeCurrent();
    mjr_freeContext(&context_);
    mj_deleteModel(model_);
  }
  GlCanvas(const GlCanvas&) = delete;
  GlCanvas& operator=(const GlCanvas&) = delete;

  // the whole buffer, in MuJoCo's pixels (origin bottom left)
  mjrRect viewport() const { return {0, 0, width_, height_}; }
  const mjrContext* context() const { return &context_; }

  // back to the fill colour everywhere
  void Fill() { mjr_rectangle(viewport(), fill_.r, fill_.g, fill_.b, 1.0f); }

  // what the buffer holds, rows top-down
  Image Read() {
    std::vector<unsigned char> bottom_up(3 * static_cast<size_t>(width_) * height_);
    mjr_readPixels(bottom_up.data(), nullptr, viewport(), &context_);
    Image image(width_, height_);
    const size_t row = 3 * static_cast<size_t>(width_);
    for (int y = 0; y < height_; ++y) {
      std::memcpy(image.rgb.data() + row * y, bottom_up.data() + row * (height_ - 1 - y), row);
    }
    return image;
  }

 private:
  GlContext& gl_;
  int width_, height_;
  Rgba fill_;
  mjModel* model_ = nullptr;
  mjrContext context_;
};

}  // namespace ddp::twin::render::testing
