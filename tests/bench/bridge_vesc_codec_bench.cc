// The VESC codec's throughput: frames encoded per second and bytes decoded per second, on the
// stream a car's link really carries at 50 Hz (GET_VALUES request, SET_RPM and SET_SERVO_POS
// out; a 73-byte GET_VALUES reply back), and one lock-step control tick of VescLink against
// VescFirmwareModel over a MemoryPipe (what the byte path adds to each twin tick).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "bridge/link/vesc_link.h"
#include "bridge/transport/memory_pipe.h"
#include "bridge/vesc/vesc_commands.h"
#include "bridge/vesc/vesc_decoder.h"
#include "bridge/vesc/vesc_firmware_model.h"
#include "bridge/vesc/vesc_frame.h"
#include "bridge/vesc/vesc_values.h"

namespace {

using namespace ddp::bridge;

VescValues SampleValues(int i) {
  VescValues v;
  v.erpm = 4614 + i % 1000;
  v.tachometer = i;
  v.input_voltage = 11.1;
  v.motor_current = 3.25;
  v.temp_fet = 35.5;
  return v;
}

void BM_EncodeCommandTick(benchmark::State& state) {
  std::vector<std::uint8_t> out;
  out.reserve(64);
  std::int32_t erpm = 0;
  for (auto _ : state) {
    out.clear();
    AppendCommandFrame(VescGetValuesRequest{}, out);
    AppendCommandFrame(VescSetRpm{erpm++ & 0x3FFF}, out);
    AppendCommandFrame(VescSetServoPos{0.53}, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(3 * state.iterations());  // frames
  state.SetBytesProcessed(static_cast<std::int64_t>(out.size()) * state.iterations());
}
BENCHMARK(BM_EncodeCommandTick)->Name("vesc/encode/command_tick");

void BM_EncodeValuesReply(benchmark::State& state) {
  std::vector<std::uint8_t> payload;
  std::vector<std::uint8_t> out;
  payload.reserve(kVescValuesFw3_60Size);
  out.reserve(kVescValuesFw3_60Size + kVescShortOverhead);
  int i = 0;
  for (auto _ : state) {
    payload.clear();
    out.clear();
    AppendValuesReply(SampleValues(i++), VescValuesLayout::kFw3_60, payload);
    AppendVescFrame(payload, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(static_cast<std::int64_t>(out.size()) * state.iterations());
}
BENCHMARK(BM_EncodeValuesReply)->Name("vesc/encode/values_reply");

// 1000 ticks of both directions interleaved, fed in chunks of state.range(0) bytes
void BM_DecodeStream(benchmark::State& state) {
  std::vector<std::uint8_t> stream;
  std::vector<std::uint8_t> payload;
  int frames = 0;
  for (int i = 0; i < 1000; ++i) {
    AppendCommandFrame(VescGetValuesRequest{}, stream);
    AppendCommandFrame(VescSetRpm{4614 + i}, stream);
    AppendCommandFrame(VescSetServoPos{0.53}, stream);
    payload.clear();
    AppendValuesReply(SampleValues(i), VescValuesLayout::kFw3_60, payload);
    AppendVescFrame(payload, stream);
    frames += 4;
  }
  const std::size_t chunk = static_cast<std::size_t>(state.range(0));
  VescDecoder decoder;
  std::uint64_t decoded = 0;
  for (auto _ : state) {
    for (std::size_t at = 0; at < stream.size(); at += chunk) {
      const std::size_t n = std::min(chunk, stream.size() - at);
      decoder.Feed({stream.data() + at, n}, 0.0,
                   [&decoded](std::span<const std::uint8_t> p) { decoded += p.size(); });
    }
  }
  benchmark::DoNotOptimize(decoded);
  if (decoder.counters().payloads != static_cast<std::uint64_t>(frames) * state.iterations()) {
    state.SkipWithError("decoder lost frames");
  }
  state.SetItemsProcessed(frames * state.iterations());
  state.SetBytesProcessed(static_cast<std::int64_t>(stream.size()) * state.iterations());
}
BENCHMARK(BM_DecodeStream)->Name("vesc/decode/stream")->Arg(1)->Arg(64)->Arg(4096);

// one control tick of the whole byte path, both ends, lock-step
void BM_LinkTick(benchmark::State& state) {
  MemoryPipe pipe;
  double now = 0.0;
  VescFirmwareModel vesc(pipe.b());
  VescLink link(pipe.a(), [&now] { return now; });
  vesc.Service(now);
  link.Service();
  std::uint64_t samples = 0;
  int i = 0;
  for (auto _ : state) {
    now += 0.02;
    vesc.SetValues(SampleValues(i++));
    link.SendTargets({4614.0, 0.53});
    vesc.Service(now);
    while (link.PollTelemetry()) ++samples;
  }
  benchmark::DoNotOptimize(samples);
  state.SetItemsProcessed(state.iterations());  // ticks
}
BENCHMARK(BM_LinkTick)->Name("vesc/link_tick/memory_pipe");

}  // namespace
