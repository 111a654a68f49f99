// SPDX-License-Identifier: GPL-3.0-or-later
// Immutable snapshots of the simulation for drawing and analysis, and the two hand-offs that
// carry them from the simulation thread to readers.
//
// Hand-off rules (docs/contributing.md#style-4):
// - Only the simulation thread touches the World. It copies what readers need into a new
//   Snapshot (make_snapshot) and publishes it; once published a Snapshot is never modified.
// - Readers hold std::shared_ptr<const Snapshot>; the model inside is shared and constant.
// - SnapshotQueue (offline rendering): lossless and bounded. push() blocks while the queue is
//   full, so a slow reader slows the simulation instead of losing frames; the time the
//   simulation spent blocked is counted (blocked_seconds) so benchmarks can report it.
// - LatestSnapshot (interactive app): a mailbox holding only the newest snapshot. publish()
//   and latest() hold the mutex only to swap a pointer, never while copying or drawing.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "sim/world.h"

namespace fragsim {

struct Snapshot {
  std::shared_ptr<const Model> model;  // constant, shared with the World
  int64_t step = 0;
  double time = 0;                                 // s
  std::vector<double> x, y, phi;                   // [polygon_count] cm, cm, rad
  std::vector<double> vx, vy, omega;               // [polygon_count] cm/s, cm/s, rad/s
  std::vector<uint8_t> beam_intact;                // [beam_count]
  std::vector<double> beam_ratio;                  // [beam_count] breaking ratio at the last evaluation
  std::vector<double> beam_strain;                 // [beam_count] eps
  std::vector<double> beam_theta_i, beam_theta_j;  // [beam_count] rad
  std::vector<int> fragment;                       // [polygon_count] fragment id (connected over intact beams)
  int fragment_count = 0;
  Energies energies;
  int contact_count = 0;
  int intact_beam_count = 0;
  std::optional<Plate> plate;  // the World's plate (sim/plate.h), for drawing; none in most scenes
};

// Copies the World's current state (on the simulation thread). O(polygons + beams).
std::shared_ptr<const Snapshot> make_snapshot(const World& world);

class SnapshotQueue {
 public:
  explicit SnapshotQueue(size_t capacity) : capacity_(capacity ? capacity : 1) {}
  // Blocks while full. Returns false (and drops the snapshot) once the queue is closed.
  bool push(std::shared_ptr<const Snapshot> snapshot);
  // Blocks while empty; nullptr once closed and drained.
  std::shared_ptr<const Snapshot> pop();
  // No more pushes; wakes every waiter.
  void close();
  double blocked_seconds() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable not_full_, not_empty_;
  std::deque<std::shared_ptr<const Snapshot>> items_;
  size_t capacity_;
  bool closed_ = false;
  double blocked_seconds_ = 0;
};

class LatestSnapshot {
 public:
  void publish(std::shared_ptr<const Snapshot> snapshot);
  std::shared_ptr<const Snapshot> latest() const;

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const Snapshot> latest_;
};

}  // namespace fragsim
