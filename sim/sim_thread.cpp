// SPDX-License-Identifier: GPL-3.0-or-later
#include <chrono>

#include "sim/fragments.h"
#include "sim/snapshot.h"

namespace fragsim {

std::shared_ptr<const Snapshot> make_snapshot(const World& world) {
  auto s = std::make_shared<Snapshot>();
  const State& state = world.state();
  const int n = world.model().polygon_count;
  s->model = world.shared_model();
  s->step = state.step;
  s->time = state.time;
  s->x = state.x[0];
  s->y = state.y[0];
  s->phi = state.phi[0];
  s->vx.resize(n);
  s->vy.resize(n);
  s->omega.resize(n);
  const double inv_dt = 1.0 / state.dt;
  for (int k = 0; k < n; ++k) {
    s->vx[k] = state.x[1][k] * inv_dt;
    s->vy[k] = state.y[1][k] * inv_dt;
    s->omega[k] = state.phi[1][k] * inv_dt;
  }
  s->beam_intact = state.beam_intact;
  s->beam_ratio = world.beam_ratio();
  s->beam_strain = world.beam_strain();
  s->beam_theta_i = world.beam_theta_i();
  s->beam_theta_j = world.beam_theta_j();
  const Model& m = world.model();
  s->fragment_count = label_fragments(n, m.beam_i, m.beam_j, state.beam_intact, &s->fragment);
  s->energies = world.energies();
  s->contact_count = world.contact_count();
  s->intact_beam_count = world.intact_beam_count();
  s->plate = world.plate();
  return s;
}

bool SnapshotQueue::push(std::shared_ptr<const Snapshot> snapshot) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (items_.size() >= capacity_ && !closed_) {
    const auto t0 = std::chrono::steady_clock::now();
    not_full_.wait(lock, [this] { return items_.size() < capacity_ || closed_; });
    blocked_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (closed_) return false;
  items_.push_back(std::move(snapshot));
  not_empty_.notify_one();
  return true;
}

std::shared_ptr<const Snapshot> SnapshotQueue::pop() {
  std::unique_lock<std::mutex> lock(mutex_);
  not_empty_.wait(lock, [this] { return !items_.empty() || closed_; });
  if (items_.empty()) return nullptr;
  auto s = std::move(items_.front());
  items_.pop_front();
  not_full_.notify_one();
  return s;
}

void SnapshotQueue::close() {
  std::lock_guard<std::mutex> lock(mutex_);
  closed_ = true;
  not_full_.notify_all();
  not_empty_.notify_all();
}

double SnapshotQueue::blocked_seconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return blocked_seconds_;
}

void LatestSnapshot::publish(std::shared_ptr<const Snapshot> snapshot) {
  std::lock_guard<std::mutex> lock(mutex_);
  latest_.swap(snapshot);  // the old one is released after the lock, by `snapshot`'s destructor
}

std::shared_ptr<const Snapshot> LatestSnapshot::latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

}  // namespace fragsim
