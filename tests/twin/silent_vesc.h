#pragma once

/// @file
/// The real car's lost link, for tests: a VESC on the far end of a pty (bridge's firmware
/// model, rolling at a fixed ERPM) that answers for a while and then falls silent, noting when
/// the silence began and when the first SET_CURRENT_BRAKE arrived after it. The tests of `twin
/// run` (CarLinkTest) and of `twin calibrate` (CalibrationRunTest) drive it over serial:DEVICE.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <span>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "bridge/transport/pty_transport.h"
#include "bridge/vesc/vesc_commands.h"
#include "bridge/vesc/vesc_decoder.h"
#include "bridge/vesc/vesc_firmware_model.h"
#include "bridge/vesc/vesc_values.h"

namespace ddp::twin::testing {

class SilentVesc {
 public:
  /// Answers for `answer_for` s from the first bytes the link sends (so a slow start-up of the
  /// run under load does not eat into the time it answers), reporting `erpm`, then reads and
  /// decodes only, for at most 10 s.
  SilentVesc(double answer_for, std::int32_t erpm)
      : t0_(std::chrono::steady_clock::now()),
        thread_([this, answer_for, erpm] { Serve(answer_for, erpm); }) {}
  ~SilentVesc() { Stop(); }
  SilentVesc(const SilentVesc&) = delete;
  SilentVesc& operator=(const SilentVesc&) = delete;

  /// --bridge serial:DEVICE for it.
  std::string bridge() const { return "serial:" + far_end_.slave_path(); }
  /// s since it started.
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
  /// Ends its thread (waiting 50 ms first for frames still on their way).
  void Stop() {
    if (!thread_.joinable()) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    done_ = true;
    thread_.join();
  }
  double silent_at() const { return silent_at_; }  ///< s; < 0 before the silence
  double brake_at() const { return brake_at_; }    ///< s; < 0 before a brake after it

 private:
  void Serve(double answer_for, std::int32_t erpm) {
    bridge::VescFirmwareModel model(far_end_);
    bridge::VescValues v;
    v.erpm = erpm;
    v.input_voltage = 11.1;
    model.SetValues(v);
    bridge::VescDecoder decoder;
    std::vector<std::uint8_t> bytes;
    double first_bytes = -1.0;
    while (!done_ && Seconds() < 10.0) {
      if (far_end_.WaitReadable(0.005) && first_bytes < 0) first_bytes = Seconds();
      if (first_bytes < 0 || Seconds() < first_bytes + answer_for) {
        model.Service(Seconds());
        continue;
      }
      if (silent_at_ < 0) silent_at_ = Seconds();
      bytes.clear();
      far_end_.Read(bytes);
      decoder.Feed(bytes, Seconds(), [&](std::span<const std::uint8_t> p) {
        const auto c = bridge::DecodeCommand(p);
        if (c && std::holds_alternative<bridge::VescSetCurrentBrake>(*c) && brake_at_ < 0) {
          brake_at_ = Seconds();
        }
      });
    }
  }

  bridge::PtyTransport far_end_;
  std::chrono::steady_clock::time_point t0_;
  std::atomic<bool> done_{false};
  std::atomic<double> silent_at_{-1.0}, brake_at_{-1.0};
  std::thread thread_;  // last: it starts once everything it uses is there
};

}  // namespace ddp::twin::testing
