#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>

namespace gaitdds::sensor_bridge {

// A DDS writer's 16-byte GUID (Fast DDS's publication handle).
using WriterId = std::array<std::uint8_t, 16>;

// What the bridge trusts on one estimate topic (gait/phase or gait/mode),
// per device: the writer it follows, and whether another writer is
// publishing for the same device — which, security or not, is never how
// gaitdds runs (one estimator, one classifier per device), so it is an
// alarm: a forger, a misconfigured second service, or a bug. No DDS: the
// reader's events and samples are passed in.
//
// The followed writer is the first that writes for a device; another one is
// adopted only once the followed writer is gone (unmatched or its liveliness
// lost), as after a restart. Without DDS Security a forger that appears
// after the real service died cannot be told from its restart: that is what
// the security layer is for (docs/security.md).
//
// A sample is its writer's proof of life, as writing is in DDS: a writer
// whose liveliness was reported lost is alive again when a sample of it
// arrives. Fast DDS reports liveliness lost and regained from two threads,
// so the two reports can arrive in the other order, and a writer that
// publishes on would otherwise stay "lost" until it is unmatched.
class EstimateWriters {
 public:
  void matched(const WriterId& writer);
  void unmatched(const WriterId& writer);
  void liveliness_lost(const WriterId& writer);
  void liveliness_regained(const WriterId& writer);

  // kRevived: from the followed writer, whose liveliness had been reported lost.
  enum class Sample { kFollowed, kRevived, kAdopted, kIntruder };
  // A sample for `device` from `writer`: only kFollowed, kRevived and
  // kAdopted ones may reach the downlink gate.
  Sample on_sample(const std::string& device, const WriterId& writer);

  // The followed writer of `device` is alive (false before any sample).
  [[nodiscard]] bool followed_alive(const std::string& device) const;
  // Another alive writer published for `device` while its followed one is alive.
  [[nodiscard]] bool intruded(const std::string& device) const;
  [[nodiscard]] std::uint64_t intruder_samples() const { return intruder_samples_; }

 private:
  [[nodiscard]] bool alive(const WriterId& writer) const;
  struct PerDevice {
    std::optional<WriterId> followed;
    std::set<WriterId> intruders;
  };
  std::set<WriterId> matched_;
  std::set<WriterId> not_alive_;
  std::map<std::string, PerDevice> devices_;
  std::uint64_t intruder_samples_ = 0;
};

}  // namespace gaitdds::sensor_bridge
