#include "twin/render/clip_recorder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "twin/render/mp4_encoder.h"
#include "twin/render/png_io.h"

namespace ddp::twin::render {

void ValidateClipOptions(const ClipOptions& o) {
  if (!(o.fps >= kMinClipFps) || !(o.fps <= kMaxClipFps)) {
    throw std::invalid_argument("--fps: " + std::to_string(o.fps) + " (expected [1, 240])");
  }
  const FrameSize& s = o.render.size;
  if (s.width < 16 || s.height < 16 || s.width > 4096 || s.height > 4096 ||
      (!o.mp4.empty() && (s.width % 2 != 0 || s.height % 2 != 0))) {
    throw std::invalid_argument("--size: " + std::to_string(s.width) + "x" +
                                std::to_string(s.height) + " (expected even sizes in [16, 4096])");
  }
  if (o.mp4.empty() && o.frames_dir.empty() && o.sheet.empty()) {
    throw std::invalid_argument("ClipOptions: no output (mp4, frames_dir or sheet)");
  }
  if (o.crf < 0 || o.crf > 51) throw std::invalid_argument("ClipOptions: crf must be in [0, 51]");
}

ClipRecorder::ClipRecorder(const mjModel& model, double timestep, ClipOptions options)
    : options_(std::move(options)), clock_(options_.fps, timestep) {
  ValidateClipOptions(options_);
  std::filesystem::path ffmpeg;
  if (!options_.mp4.empty()) ffmpeg = CheckFfmpeg();
  gl_ = std::make_unique<GlContext>(options_.gl);
  renderer_ = std::make_unique<SceneRenderer>(*gl_, model, options_.render);
  if (!options_.mp4.empty()) {
    Mp4Options mp4;
    mp4.fps = options_.fps;
    mp4.crf = options_.crf;
    mp4.ffmpeg = ffmpeg;
    sinks_.push_back(std::make_unique<Mp4Encoder>(options_.mp4, options_.render.size.width,
                                                  options_.render.size.height, mp4));
  }
  if (!options_.frames_dir.empty()) {
    sinks_.push_back(std::make_unique<PngFrameWriter>(options_.frames_dir));
  }
  for (const double t : options_.keep_times) {
    if (std::isfinite(t) && t >= 0.0) keep_frames_.push_back(std::llround(t * options_.fps));
  }
}

ClipRecorder::~ClipRecorder() = default;

bool ClipRecorder::FrameDue(double t) const {
  return !finished_ && clock_.StepOfFrame(next_frame_) <= clock_.StepAt(t);
}

void ClipRecorder::Emit(const Image& frame) {
  for (const auto& sink : sinks_) sink->Write(frame);
  ++emitted_;
}

bool ClipRecorder::OnPhysicsStep(const mjData& data, double t, const OverlayFrame& overlay) {
  if (!FrameDue(t)) return false;
  const std::int64_t step = clock_.StepAt(t);
  // every frame whose step has come (several only when fps exceeds the physics rate)
  while (clock_.StepOfFrame(next_frame_) <= step) {
    if (pending_) Emit(last_);
    const double frame_t = clock_.TimeOfFrame(next_frame_);
    // one render per step: frames sharing a step share its pixels
    if (!pending_ || clock_.StepOfFrame(*pending_) != step) {
      last_ = renderer_->Render(data, frame_t, &overlay);
    }
    pending_ = next_frame_++;
    last_time_ = frame_t;
    if (*pending_ == 0) Keep("start");
    if (*pending_ % spare_stride_ == 0) {
      spares_.push_back({{last_, last_time_, ""}, *pending_});
      if (static_cast<int>(spares_.size()) > kMaxSpares) {
        // thin to every other one: the stride doubles, the spread stays even
        spare_stride_ *= 2;
        std::erase_if(spares_, [this](const Kept& k) { return k.index % spare_stride_ != 0; });
      }
    }
    if (std::find(keep_frames_.begin(), keep_frames_.end(), *pending_) != keep_frames_.end()) {
      Keep("");
    }
  }
  return true;
}

void ClipRecorder::Keep(const std::string& label) {
  if (!pending_) return;
  for (Kept& k : kept_) {
    // a label names one moment (the latest wins); unlabelled frames are kept_times, each kept
    if (k.frame.label != label || (label.empty() && k.index != *pending_)) continue;
    if (k.index != *pending_) k = {{last_, last_time_, label}, *pending_};
    return;
  }
  kept_.push_back({{last_, last_time_, label}, *pending_});
}

void ClipRecorder::KeepFrame(const std::string& label) {
  if (!finished_) Keep(label);
}

ClipSummary ClipRecorder::Finish(double t_end) {
  if (finished_) throw std::logic_error("ClipRecorder::Finish called twice");
  finished_ = true;
  const std::int64_t count = clock_.FrameCount(t_end);
  // the last frame belongs to the clip only if it starts before the end
  if (pending_ && *pending_ < count) Emit(last_);
  if (pending_) Keep("end");
  for (const auto& sink : sinks_) sink->Close();
  if (!options_.sheet.empty() && !kept_.empty()) {
    WritePng(options_.sheet, ComposeContactSheet(SheetFrames(), options_.sheet_layout));
  }
  ClipSummary s;
  s.frames = emitted_;
  s.duration_s = static_cast<double>(emitted_) / options_.fps;
  s.rendered = next_frame_;
  s.gl = gl_->description();
  s.dropped_geoms = renderer_->dropped_geoms();
  return s;
}

std::vector<SheetFrame> ClipRecorder::KeptFrames() const {
  std::vector<const Kept*> order;
  for (const Kept& k : kept_) order.push_back(&k);
  std::stable_sort(order.begin(), order.end(),
                   [](const Kept* a, const Kept* b) { return a->index < b->index; });
  // one tile per frame, its labels joined ("start, reveal")
  std::vector<SheetFrame> frames;
  std::int64_t last = -1;
  for (const Kept* k : order) {
    if (k->index == last && !frames.empty()) {
      if (!k->frame.label.empty()) {
        frames.back().label += (frames.back().label.empty() ? "" : ", ") + k->frame.label;
      }
      continue;
    }
    frames.push_back(k->frame);
    last = k->index;
  }
  return frames;
}

std::vector<SheetFrame> ClipRecorder::SheetFrames() const {
  std::vector<SheetFrame> tiles = KeptFrames();
  std::vector<const Kept*> left;
  for (const Kept& k : spares_) left.push_back(&k);
  while (static_cast<int>(tiles.size()) < options_.sheet_min_tiles && !left.empty()) {
    // the spare farthest from every tile: the largest gap in the sheet's time line is halved
    size_t best = 0;
    double best_gap = -1.0;
    for (size_t i = 0; i < left.size(); ++i) {
      double gap = std::numeric_limits<double>::infinity();
      for (const SheetFrame& f : tiles)
        gap = std::min(gap, std::abs(f.time_s - left[i]->frame.time_s));
      if (gap > best_gap) {
        best_gap = gap;
        best = i;
      }
    }
    if (best_gap <= 0.0) break;  // every spare is already a tile
    tiles.push_back(left[best]->frame);
    left.erase(left.begin() + static_cast<std::ptrdiff_t>(best));
  }
  std::stable_sort(tiles.begin(), tiles.end(),
                   [](const SheetFrame& a, const SheetFrame& b) { return a.time_s < b.time_s; });
  return tiles;
}

}  // namespace ddp::twin::render
