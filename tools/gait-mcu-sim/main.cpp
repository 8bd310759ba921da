// gait-mcu-sim: plays the prosthesis MCU. Streams a simulated or recorded walk
// as MCU frames (docs/mcu-protocol.md) over a pseudo-terminal or UDP at
// 200 Hz, and prints and logs what the sensor bridge sends back.
#include <time.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "downlink_monitor.hpp"
#include "gaitdds/mcu_link/pseudo_terminal.hpp"
#include "gaitdds/mcu_link/raw_units.hpp"
#include "gaitdds/mcu_link/udp_link.hpp"
#include "gaitdds/offline/eval/evaluate.hpp"
#include "gaitdds/offline/eval/scores.hpp"
#include "gaitdds/offline/eval/standstill_timing.hpp"
#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/offline/sim/scenarios.hpp"
#include "gaitdds/offline/training/dataset.hpp"
#include "gaitdds/tools/command_line.hpp"
#include "options.hpp"
#include "uplink_streamer.hpp"

namespace {

using namespace gaitdds;
using mcu_sim::Options;
using offline::formats::ModeLabel;

const char* mode_name(std::uint8_t mode) { return mode == 0 ? "LW" : mode == 1 ? "SA" : mode == 2 ? "SD" : "?"; }

offline::formats::Recording load_walk(const Options& o) {
  if (!o.recording_path.empty()) {
    return offline::formats::read_recording(o.recording_path);
  }
  return offline::sim::GaitSimulator(offline::sim::named_scenario(o.scenario, o.seed)).simulate();
}

void sleep_until(const timespec& deadline) {
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
}

timespec add_ns(timespec t, std::int64_t ns) {
  const std::int64_t total = t.tv_nsec + ns;
  t.tv_sec += static_cast<time_t>(total / 1'000'000'000);
  t.tv_nsec = static_cast<long>(total % 1'000'000'000);
  return t;
}

// The first instant after `now` that lies offset_ns into a period of CLOCK_MONOTONIC's grid of
// period_ns: simulated MCUs started together then send in a known phase to each other.
timespec next_on_period_grid(const timespec& now, std::int64_t period_ns, std::int64_t offset_ns) {
  const std::int64_t now_ns = static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
  std::int64_t at_ns = now_ns - now_ns % period_ns + offset_ns % period_ns;
  while (at_ns <= now_ns) {
    at_ns += period_ns;
  }
  return add_ns(timespec{}, at_ns);
}

void print_summary(const mcu_sim::DownlinkStats& s, const mcu_sim::UplinkStreamer& uplink) {
  std::vector<double> ages = s.valid_age_us;
  std::sort(ages.begin(), ages.end());
  std::printf("\nuplink: %llu IMU frames sent, %llu refused by the link (nobody reading), %llu other frames refused\n",
              static_cast<unsigned long long>(uplink.sent()), static_cast<unsigned long long>(uplink.refused()),
              static_cast<unsigned long long>(uplink.side_frames_refused()));
  std::printf("downlink: %llu valid answers, %llu invalid answers, %llu watchdog frames, %llu bad frames\n",
              static_cast<unsigned long long>(s.answers_valid), static_cast<unsigned long long>(s.answers_invalid),
              static_cast<unsigned long long>(s.watchdog_frames),
              static_cast<unsigned long long>(s.decoder.rejected_frames()));
  if (s.decoder.rejected_frames() > 0) {
    std::printf("  last bad frame: %s\n", s.last_decoder_error);
  }
  for (const auto& [bit, count] : s.invalid_reason_bits) {
    std::printf("  invalid because %-31s %llu frames\n", (mcu_link::describe_invalid_reasons(bit) + ":").c_str(),
                static_cast<unsigned long long>(count));
  }
  if (!ages.empty()) {
    std::printf(
        "round trip (bridge receives the sample → estimate goes down): median %.0f µs, p99 %.0f µs, max %.0f µs\n",
        ages[ages.size() / 2], ages[std::min(ages.size() - 1, ages.size() * 99 / 100)], ages.back());
  }
}

// For each stop of the walk: how long after the leg came to rest (the end
// of the last stride) answers still went down valid, i.e. walking.
void print_stops(const mcu_sim::DownlinkStats& s, const offline::formats::Recording& walk, std::uint32_t first_seq) {
  for (const offline::eval::Stop& stop : offline::eval::stops(walk)) {
    std::optional<std::size_t> last_valid;
    for (const auto& a : s.answers) {
      const std::size_t i = a.source_seq - first_seq;
      if (a.valid != 0 && i >= stop.rest_onset && i < stop.end) {
        last_valid = std::max(last_valid.value_or(i), i);
      }
    }
    const double rate_hz = walk.metadata.sample_rate_hz;
    const double lag_ms = last_valid ? 1000.0 * static_cast<double>(*last_valid + 1 - stop.rest_onset) / rate_hz : 0.0;
    std::printf("stop at t = %.2f s: walking answers went down until %.0f ms after the leg came to rest\n",
                static_cast<double>(stop.rest_onset) / rate_hz, lag_ms);
  }
}

// How the valid answers compare with the walk's labels (simulator truth or
// a labelled recording): what a person wants to know after a run.
void print_accuracy(const mcu_sim::DownlinkStats& s, const offline::formats::Recording& walk, std::uint32_t first_seq) {
  const std::vector<bool> near_change =
      offline::training::near_mode_change(walk.mode, offline::eval::kPaperTransitionMarginSamples);
  offline::eval::ScoreAccumulator steady, all;
  std::size_t walking_answered_valid = 0, standing_answered = 0, standing_answered_valid = 0;
  for (const auto& a : s.answers) {
    const std::size_t i = a.source_seq - first_seq;
    if (i >= walk.size()) {
      continue;
    }
    const bool walking = offline::formats::is_gait_mode(walk.mode[i]);
    if (!walking) {
      ++standing_answered;
      standing_answered_valid += a.valid != 0 ? 1U : 0U;
      continue;
    }
    if (a.valid == 0) {
      continue;
    }
    ++walking_answered_valid;
    for (auto* scores : {&all, near_change[i] ? nullptr : &steady}) {
      if (scores != nullptr) {
        scores->add_phase(walk.phase_percent[i], a.phase_percent);
        scores->add_slope(walk.slope_deg[i], a.slope_deg);
        scores->add_mode(static_cast<std::size_t>(walk.mode[i]), a.mode);
      }
    }
  }
  const std::size_t walking_samples = static_cast<std::size_t>(
      std::count_if(walk.mode.begin(), walk.mode.end(), [](auto m) { return offline::formats::is_gait_mode(m); }));
  if (walking_samples == 0 || walk.phase_percent.empty()) {
    return;
  }
  std::printf("valid answers for %.1f %% of the %zu walking samples",
              100.0 * static_cast<double>(walking_answered_valid) / static_cast<double>(walking_samples),
              walking_samples);
  if (standing_answered > 0) {
    std::printf("; standing: %zu of %zu answers were valid", standing_answered_valid, standing_answered);
  }
  std::printf("\n");
  const auto line = [](const char* what, const offline::eval::Scores& sc) {
    std::printf("  %-42s phase MAE %5.2f %%  slope MAE %5.2f°  mode accuracy %6.2f %%  (%zu samples)\n", what,
                sc.phase_mae_percent, sc.slope_mae_deg, 100.0 * sc.accuracy, sc.phase_samples);
  };
  line("steady gait (> 1.29 s from a mode change):", steady.scores());
  line("all walking, transitions included:", all.scores());
  print_stops(s, walk, first_seq);
}

void add_options(CLI::App& app, Options& o) {
  auto* pty = app.add_option("--pty", o.pty_path, "create a pseudo-terminal; this path becomes a symlink to it");
  auto* udp = app.add_option("--udp-bridge", o.udp_bridge, "send UDP datagrams to the bridge at address:port");
  pty->excludes(udp);
  app.add_option("--udp-listen", o.udp_listen, "local UDP address:port for the downlink")->capture_default_str();
  app.add_option("--recording", o.recording_path, "stream this recording (CSV + YAML) instead of a simulated walk");
  app.add_option("--scenario", o.scenario, "simulated walk: demo or transitions")->capture_default_str();
  app.add_option("--seed", o.seed, "simulation seed")->capture_default_str();
  app.add_option("--device-index", o.device_index, "device_index in the frames")->capture_default_str();
  app.add_option("--devices", o.devices,
                 "simulate this many devices, --device-index and the ones after it, each streaming the walk "
                 "(foot force and button frames, faults and the uplink log: the first only)")
      ->capture_default_str();
  app.add_option("--acc-range-g", o.ranges.acc_range_g, "accelerometer full scale (must match the bridge)")
      ->capture_default_str();
  app.add_option("--gyro-range-dps", o.ranges.gyro_range_dps, "gyroscope full scale (must match the bridge)")
      ->capture_default_str();
  app.add_option("--mounting", o.mounting, "sensor axes along anterior,proximal,right (as in the bridge config)")
      ->capture_default_str();
  app.add_option("--start-delay-s", o.start_delay_s, "wait before streaming (bridge and services start)")
      ->capture_default_str();
  app.add_option("--period-offset-us", o.period_offset_us,
                 "send the first sample this far into a sample period of CLOCK_MONOTONIC's grid of periods, so that "
                 "MCUs started together send in a known phase to each other (default: when the start delay ends)")
      ->check(CLI::Range(0, 1'000'000));
  app.add_option("--linger-s", o.linger_s, "keep listening to the downlink after the last sample")
      ->capture_default_str();
  app.add_option("--speed", o.speed, "playback speed (1 = real time)")->capture_default_str();
  app.add_option("--first-seq", o.first_seq, "sequence number of the first sample")->capture_default_str();
  app.add_option("--drop-every", o.drop_every, "fault: do not send every Nth sample (sequence gaps)");
  app.add_option("--corrupt-every", o.corrupt_every, "fault: flip bits in every Nth IMU frame (CRC errors)");
  app.add_option("--garbage-every", o.garbage_every, "fault: garbage bytes before every Nth IMU frame");
  app.add_option("--replay-every", o.replay_every, "fault: send every Nth IMU frame twice (a replayed frame)");
  app.add_option("--auth-key-file", o.auth_key_file,
                 "authenticate frames with this pre-shared key (protocol version 2; the bridge's link.auth_key_file)");
  app.add_option("--print-every-s", o.print_every_s, "seconds between printed lines (0 = none)")->capture_default_str();
  app.add_option("--uplink-log", o.uplink_log,
                 "CSV of every IMU frame: seq, time, raw counts, sent, when (CLOCK_MONOTONIC ns)");
  app.add_option("--downlink-log", o.downlink_log, "CSV of every downlink frame received");
}

std::unique_ptr<mcu_link::ByteLink> open_link(const Options& o) {
  if (!o.pty_path.empty()) {
    return std::make_unique<mcu_link::PseudoTerminal>(o.pty_path);
  }
  return std::make_unique<mcu_link::UdpLink>(mcu_link::UdpEndpoint::parse(o.udp_listen),
                                             mcu_link::UdpEndpoint::parse(o.udp_bridge));
}

// One line: the walk's truth at sample i next to the latest downlink frame.
void print_progress(const offline::formats::Recording& walk, std::size_t i, const mcu_sim::DownlinkMonitor& monitor) {
  const auto d = monitor.latest();
  std::printf("t %6.2f s | truth %-2s %6.1f%% %+5.1f° | downlink ", walk.time_s[i],
              offline::formats::to_string(walk.mode[i]), walk.phase_percent[i], walk.slope_deg[i]);
  if (!d) {
    std::printf("nothing yet\n");
  } else if (d->valid != 0) {
    std::printf("valid   %-2s %6.1f%% %+5.1f° (seq %u, age %u µs)\n", mode_name(d->mode), d->phase_percent,
                d->slope_deg, d->source_seq, d->age_us);
  } else {
    std::printf("INVALID (%s)\n", mcu_link::describe_invalid_reasons(d->invalid_reasons).c_str());
  }
  std::fflush(stdout);
}

// Sends every sample on the walk's own clock (× speed), printing as asked.
void stream(const Options& o, const offline::formats::Recording& walk, mcu_sim::UplinkStreamer& streamer,
            const mcu_sim::DownlinkMonitor& monitor) {
  const auto period_ns = static_cast<std::int64_t>(1e9 / (walk.metadata.sample_rate_hz * o.speed));
  const auto print_every = static_cast<std::size_t>(std::max(1.0, o.print_every_s * walk.metadata.sample_rate_hz));
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  if (o.period_offset_us >= 0) {
    next = next_on_period_grid(next, period_ns, o.period_offset_us * 1000);
    sleep_until(next);
  }
  for (std::size_t i = 0; i < walk.size(); ++i) {
    streamer.send_sample(i);
    if (o.print_every_s > 0 && i % print_every == 0) {
      print_progress(walk, i, monitor);
    }
    next = add_ns(next, period_ns);
    sleep_until(next);
  }
}

void run(const Options& o) {
  const offline::formats::Recording walk = load_walk(o);
  const std::unique_ptr<mcu_link::ByteLink> link = open_link(o);
  std::printf("gait-mcu-sim: %zu samples (%.1f s at %.0f Hz) over %s, device index %d%s\n", walk.size(),
              static_cast<double>(walk.size()) / walk.metadata.sample_rate_hz, walk.metadata.sample_rate_hz,
              link->describe().c_str(), o.device_index,
              o.devices > 1 ? (" and the " + std::to_string(o.devices - 1) + " after it").c_str() : "");
  std::fflush(stdout);
  const std::optional<mcu_link::LinkKey> key =
      o.auth_key_file.empty() ? std::nullopt : std::optional(mcu_link::load_link_key(o.auth_key_file));
  mcu_sim::DownlinkMonitor monitor(
      *link, o.downlink_log.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.downlink_log), key);
  if (key) {
    std::printf("gait-mcu-sim: frames authenticated (protocol version 2, %s)\n", o.auth_key_file.c_str());
  }
  mcu_sim::UplinkStreamer streamer(o, *link, walk, mcu_link::FrameEncoder::starting_now(key));
  std::this_thread::sleep_for(std::chrono::duration<double>(o.start_delay_s));
  stream(o, walk, streamer, monitor);
  std::this_thread::sleep_for(std::chrono::duration<double>(o.linger_s));
  monitor.stop();
  const mcu_sim::DownlinkStats stats = monitor.stats();
  print_summary(stats, streamer);
  print_accuracy(stats, walk, o.first_seq);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "gait-mcu-sim: plays the prosthesis MCU for the sensor bridge. Streams a simulated or recorded walk as MCU\n"
      "frames at 200 Hz over a pseudo-terminal or UDP and prints what comes back on the downlink."};
  Options o;
  add_options(app, o);
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }
  if (o.pty_path.empty() && o.udp_bridge.empty()) {
    std::fprintf(stderr, "gait-mcu-sim: give --pty PATH or --udp-bridge ADDRESS:PORT\n");
    return 2;
  }
  if (o.device_index < 0 || o.devices < 1 || o.device_index + o.devices > 256) {
    std::fprintf(stderr, "gait-mcu-sim: --device-index and --devices must stay within device indexes 0..255\n");
    return 2;
  }
  if (!(o.speed > 0.0)) {
    std::fprintf(stderr, "gait-mcu-sim: --speed must be > 0\n");
    return 2;
  }
  try {
    run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-mcu-sim: %s\n", e.what());
    return 2;
  }
  return 0;
}
