#include "twin/render/scene_renderer.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "twin/render/hud.h"
#include "twin/render/scene_markers.h"

namespace ddp::twin::render {
namespace {

// paints the geoms of `group` of each tinted body in the model's copy (its rgba is the
// renderer's own: the physics' model is never touched)
void ApplyTints(const std::vector<BodyTint>& tints, mjModel* m) {
  for (const BodyTint& tint : tints) {
    const int body = mj_name2id(m, mjOBJ_BODY, tint.body.c_str());
    if (body < 0) continue;  // not in this model: nothing to paint
    for (int g = m->body_geomadr[body]; g >= 0 && g < m->body_geomadr[body] + m->body_geomnum[body];
         ++g) {
      if (m->geom_group[g] != tint.group) continue;
      float* rgba = m->geom_rgba + 4 * g;
      rgba[0] = tint.colour.r;
      rgba[1] = tint.colour.g;
      rgba[2] = tint.colour.b;
    }
  }
}

// the camera's framing fits the frame the renderer draws: the model's field of view, the
// frame's aspect
CameraParams RigParams(const RenderOptions& options, const mjModel& model) {
  CameraParams p = options.camera_params;
  p.fovy_deg = model.vis.global.fovy;
  p.aspect = static_cast<double>(options.size.width) / options.size.height;
  return p;
}

}  // namespace

SceneRenderer::SceneRenderer(GlContext& gl, const mjModel& model, const RenderOptions& options)
    : gl_(gl), options_(options), rig_(options.camera, RigParams(options, model)) {
  follow_body_ = mj_name2id(&model, mjOBJ_BODY, options.follow_body.c_str());
  if (follow_body_ < 0) {
    throw std::invalid_argument("SceneRenderer: the model has no body '" + options.follow_body +
                                "' to follow");
  }
  const int w = options.size.width, h = options.size.height;
  model_ = mj_copyModel(nullptr, &model);
  if (model_ == nullptr) throw std::runtime_error("SceneRenderer: mj_copyModel failed");
  // a larger off-screen buffer than the frame costs about 40 % of the frame rate
  model_->vis.global.offwidth = w;
  model_->vis.global.offheight = h;
  model_->stat.extent = options.extent_m;
  if (options.quality == Quality::kFast) model_->vis.quality.offsamples = 0;

  gl_.MakeCurrent();
  mjv_defaultOption(&vis_);
  mjv_defaultCamera(&camera_);
  mjv_defaultScene(&scene_);
  mjv_makeScene(model_, &scene_, model_->ngeom + options.max_overlay_geoms + 100);
  const bool pretty = options.quality == Quality::kPretty;
  scene_.flags[mjRND_SHADOW] = pretty;
  scene_.flags[mjRND_REFLECTION] = pretty;
  mjr_defaultContext(&context_);
  // MuJoCo draws no text here (FreeType does, text_layer.h): its smallest font is enough
  mjr_makeContext(model_, &context_, mjFONTSCALE_50);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN || context_.offWidth < w || context_.offHeight < h) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    mj_deleteModel(model_);
    throw GlUnavailable("GL backend " + std::string(ToString(gl.backend())) + ": no " +
                        std::to_string(w) + "x" + std::to_string(h) + " off-screen buffer");
  }
  width_scale_ = static_cast<float>(h) / 480.0f;
  fonts_ = std::make_unique<Fonts>();
  st_ = std::make_unique<StInsetPainter>();
  speed_ = std::make_unique<SpeedTracePainter>();
  bottom_up_.resize(3 * static_cast<size_t>(w) * h);
  image_ = Image(w, h);
}

SceneRenderer::~SceneRenderer() {
  // GL objects go with their context: make it current first
  try {
    gl_.MakeCurrent();
  } catch (const GlUnavailable&) {  // nothing better to do in a destructor
  }
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  mj_deleteModel(model_);
}

const Image& SceneRenderer::Render(const mjData& data, double t, const OverlayFrame* overlay) {
  gl_.MakeCurrent();
  const mjtNum* p = data.xpos + 3 * follow_body_;
  const mjtNum* r = data.xmat + 9 * follow_body_;  // row-major: column 0 = body x axis
  rig_.Update(p[0], p[1], p[2], std::atan2(r[3], r[0]), t,
              overlay != nullptr ? overlay->camera_focus : std::nullopt);
  rig_.Apply(&camera_);
  if (overlay != nullptr) ApplyTints(overlay->tints, model_);
  // mjv_updateScene takes mjData* but only reads it (rendering.md)
  mjv_updateScene(model_, const_cast<mjData*>(&data), &vis_, nullptr, &camera_, mjCAT_ALL, &scene_);
  const OverlaySet& on = options_.overlays;
  if (overlay != nullptr && on.paths) {
    dropped_geoms_ += AppendPolylines(overlay->paths, width_scale_, &scene_);
  }

  const int w = options_.size.width, h = options_.size.height;
  const mjrRect viewport = {0, 0, w, h};
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjr_render(viewport, &scene_, &context_);
  labels_.clear();
  if (overlay != nullptr) {
    if (on.st) {
      const int iw = static_cast<int>(0.40 * w), ih = static_cast<int>(0.40 * h);
      st_->Draw(overlay->st, {w - iw - 4, 4, iw, ih}, h, fonts_.get(), &context_, &labels_);
    }
    if (on.speed) {
      const int iw = static_cast<int>(0.30 * w), ih = static_cast<int>(0.24 * h);
      speed_->Draw(overlay->speed, t, {4, 4, iw, ih}, h, &context_, &labels_);
    }
  }
  mjr_readPixels(bottom_up_.data(), nullptr, viewport, &context_);
  // MuJoCo reads rows bottom-up; images are top-down
  const size_t row = 3 * static_cast<size_t>(w);
  for (int y = 0; y < h; ++y) {
    std::memcpy(image_.rgb.data() + row * y, bottom_up_.data() + row * (h - 1 - y), row);
  }
  // text and the HUD on the image: FreeType's, not GL's
  DrawLabels(labels_, fonts_.get(), &image_);
  if (overlay != nullptr && on.hud) DrawHud(overlay->hud, overlay->st.futures, t, fonts_.get(), &image_);
  return image_;
}

std::optional<std::array<double, 2>> SceneRenderer::Project(
    const std::array<double, 3>& world) const {
  const mjvGLCamera cam = mjv_averageCamera(&scene_.camera[0], &scene_.camera[1]);
  double v[3], right[3];
  for (int i = 0; i < 3; ++i) v[i] = world[i] - cam.pos[i];
  right[0] = cam.forward[1] * cam.up[2] - cam.forward[2] * cam.up[1];
  right[1] = cam.forward[2] * cam.up[0] - cam.forward[0] * cam.up[2];
  right[2] = cam.forward[0] * cam.up[1] - cam.forward[1] * cam.up[0];
  const double z = v[0] * cam.forward[0] + v[1] * cam.forward[1] + v[2] * cam.forward[2];
  if (z <= cam.frustum_near) return std::nullopt;
  const double x = v[0] * right[0] + v[1] * right[1] + v[2] * right[2];
  const double y = v[0] * cam.up[0] + v[1] * cam.up[1] + v[2] * cam.up[2];
  // mjr_render sets the frustum's half width from the viewport's aspect ratio
  const double w = options_.size.width, h = options_.size.height;
  const double half_width = 0.5 * (w / h) * (cam.frustum_top - cam.frustum_bottom);
  const double xn = x * cam.frustum_near / z, yn = y * cam.frustum_near / z;
  const double px = (xn - (cam.frustum_center - half_width)) / (2.0 * half_width) * w;
  const double py = (yn - cam.frustum_bottom) / (cam.frustum_top - cam.frustum_bottom) * h;
  return std::array<double, 2>{px, h - py};
}

}  // namespace ddp::twin::render
