#include "twin/clip/clip_session.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "planner/core/escape_control.h"
#include "planner/core/plain_number.h"
#include "twin/render/frame_clock.h"
#include "twin/render/gl_context.h"
#include "twin/render/mp4_encoder.h"
#include "twin/render/text.h"

namespace ddp::twin {

namespace {

namespace fs = std::filesystem;

// a parse error of a render library parser is the user's: an InputError, prefixed with the
// option when it does not say it
template <typename F>
auto Named(const char* option, const std::string& value, F parse) {
  try {
    return parse(value);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    if (what.rfind(option, 0) == 0) throw InputError(what);
    throw InputError(std::string(option) + " '" + value + "': " + what);
  }
}

double ParseFps(const std::string& text) {
  const std::optional<double> v = planner::ParsePlainNumber(text);  // as every option's number
  const double fps = v.value_or(0.0);
  if (!(fps >= render::kMinClipFps && fps <= render::kMaxClipFps)) {
    throw InputError("--fps '" + planner::EscapeControl(text) + "': expected a number in [1, 240]");
  }
  return fps;
}

// the file's directory must exist: a typo fails before the run, not after it
void RequireDirectoryOf(const char* option, const fs::path& file) {
  if (file.empty()) return;
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  if (!fs::is_directory(dir)) {
    throw InputError(std::string(option) + " " + file.string() + ": no directory " + dir.string());
  }
}

}  // namespace

render::ClipOptions ParseClipRequest(const ClipRequest& r) {
  render::ClipOptions o;
  o.mp4 = r.clip;
  o.frames_dir = r.frames;
  o.sheet = r.sheet;
  o.render.size = Named("--size", r.size, render::ParseFrameSize);
  o.fps = ParseFps(r.fps);
  o.render.camera = Named("--camera", r.camera, render::ParseCameraMode);
  o.render.quality = Named("--quality", r.quality, render::ParseQuality);
  o.render.overlays = Named("--overlay", r.overlay, render::ParseOverlays);
  o.gl = Named("--gl", r.gl, render::ParseGlBackend);
  if (!o.mp4.empty() && o.mp4.extension() != ".mp4") {
    throw InputError("--clip " + r.clip + ": expected a .mp4 file");
  }
  if (!o.sheet.empty() && o.sheet.extension() != ".png") {
    throw InputError("--sheet " + r.sheet + ": expected a .png file");
  }
  if (r.Any()) {
    try {
      render::ValidateClipOptions(o);  // fps, size; an output is asked for
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());  // it names the option
    }
  }
  return o;
}

void PreflightClip(const render::ClipOptions& o) {
  RequireDirectoryOf("--clip", o.mp4);
  RequireDirectoryOf("--sheet", o.sheet);
  if (!o.frames_dir.empty() && fs::exists(o.frames_dir) && !fs::is_directory(o.frames_dir)) {
    throw InputError("--frames " + o.frames_dir.string() + ": not a directory");
  }
  // frame_000001.png of an earlier run would be written over, or mixed with this run's
  std::error_code ec;
  if (!o.frames_dir.empty() && fs::is_directory(o.frames_dir, ec) &&
      !fs::is_empty(o.frames_dir, ec)) {
    throw InputError("--frames " + o.frames_dir.string() +
                     ": not empty (frames never replace files: give a new or an empty folder)");
  }
  if (!o.mp4.empty()) render::CheckFfmpeg();
  render::CheckFonts();
  render::ProbeGl(o.gl);
}

ClipSession::ClipSession(render::ClipOptions options, OverlayIdentity identity)
    : options_(std::move(options)), overlay_(std::move(identity)) {}

ClipSession::~ClipSession() = default;

void ClipSession::Attach(EpisodeOptions* episode) {
  episode->drawn = true;
  auto step = std::move(episode->on_step);
  episode->on_step = [this, step](const World& world, double t) {
    if (step) step(world, t);
    OnStep(world, t);
  };
  auto stack = std::move(episode->on_stack);
  episode->on_stack = [this, stack](const planner::AutonomyStack& s, double t) {
    if (stack) stack(s, t);
    OnStack(s, t);
  };
}

void ClipSession::OnStep(const World& world, double t) {
  if (!recorder_) {
    recorder_ = std::make_unique<render::ClipRecorder>(world.model(), world.timestep(), options_);
    overlay_.OnStart(world.Ego().speed);  // the t = 0 frame comes before the first tick
  }
  t_last_ = t;
  overlay_.SetCameraFocus(focus_.Focus(world));
  const bool rendered = recorder_->OnPhysicsStep(world.data(), t, overlay_.frame());
  if (rendered && reveal_pending_) {
    recorder_->KeepFrame("reveal");
    reveal_pending_ = false;
  }
  if (rendered && braking_pending_) {
    recorder_->KeepFrame("first braking");
    braking_pending_ = false;
  }
  // the closest approach: the latest frame at a new minimum of the clearance
  double clearance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < world.agent_count(); ++i) clearance = std::min(clearance, world.Clearance(i));
  if (clearance < min_clearance_) {
    min_clearance_ = clearance;
    recorder_->KeepFrame("closest approach");
  }
}

void ClipSession::OnStack(const planner::AutonomyStack& stack, double t) {
  overlay_.OnStack(stack, t);
  focus_.OnStack(stack);
  const planner::StackWatch& w = stack.watch();
  if (!braked_ && w.planned && w.followed_branch < static_cast<int>(w.plan.branches.size())) {
    const Eigen::VectorXd& a = w.plan.branches[w.followed_branch].trajectory.a;
    if (a.size() > 1 && a[1] <= -kFirstBrakingMps2) braked_ = braking_pending_ = true;
  }
  if (reveal_.Observe(stack.watch(), t) == RevealDetector::Tick::kReveal) reveal_pending_ = true;
}

render::ClipSummary ClipSession::Finish() {
  if (!recorder_) throw std::logic_error("ClipSession::Finish: the episode never ran");
  return recorder_->Finish(t_last_);
}

std::vector<render::SheetFrame> ClipSession::KeptFrames() const {
  return recorder_ ? recorder_->KeptFrames() : std::vector<render::SheetFrame>{};
}

}  // namespace ddp::twin
