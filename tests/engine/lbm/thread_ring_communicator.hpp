// ThreadRingCommunicator: the slab communicator of engine/core/axis_slabs.hpp
// between std::threads of one process, one "rank" each, so that the engine's
// domain decomposition is tested without MPI (and under the sanitizers).
#pragma once

#include <algorithm>
#include <barrier>
#include <functional>
#include <span>
#include <thread>
#include <vector>

#include "engine/core/axis_slabs.hpp"

namespace pf::testing {

// What the ranks post for each other between two barriers.
class ThreadRing {
 public:
  explicit ThreadRing(int ranks) : ranks_(ranks), barrier_(ranks), posts_(ranks), values_(ranks) {}
  int ranks() const { return ranks_; }

 private:
  friend class ThreadRingCommunicator;
  struct Post {
    std::span<const double> first, second;
  };
  int ranks_;
  std::barrier<> barrier_;
  std::vector<Post> posts_;
  std::vector<int> values_;
};

class ThreadRingCommunicator final : public SlabCommunicator {
 public:
  ThreadRingCommunicator(ThreadRing& ring, int rank) : ring_(ring), rank_(rank) {}
  int rank() const override { return rank_; }
  int ranks() const override { return ring_.ranks(); }
  void exchange_with_neighbours(std::span<const double> to_previous, std::span<const double> to_next,
                                std::span<double> from_previous,
                                std::span<double> from_next) override {
    const int previous = (rank_ + ranks() - 1) % ranks(), next = (rank_ + 1) % ranks();
    ring_.posts_[rank_] = {to_previous, to_next};
    ring_.barrier_.arrive_and_wait();
    std::ranges::copy(ring_.posts_[previous].second, from_previous.begin());
    std::ranges::copy(ring_.posts_[next].first, from_next.begin());
    ring_.barrier_.arrive_and_wait();
  }
  void all_gather(std::span<const double> mine, std::span<const int>, std::span<double> all) override {
    gather(mine, all, true);
  }
  void gather_to_first(std::span<const double> mine, std::span<const int>,
                       std::span<double> all) override {
    gather(mine, all, rank_ == 0);
  }
  int max_over_ranks(int value) override {
    ring_.values_[rank_] = value;
    ring_.barrier_.arrive_and_wait();
    const int result = *std::ranges::max_element(ring_.values_);
    ring_.barrier_.arrive_and_wait();
    return result;
  }

 private:
  void gather(std::span<const double> mine, std::span<double> all, bool receive) {
    ring_.posts_[rank_] = {mine, {}};
    ring_.barrier_.arrive_and_wait();
    if (receive) {
      auto to = all.begin();
      for (const ThreadRing::Post& post : ring_.posts_) to = std::ranges::copy(post.first, to).out;
    }
    ring_.barrier_.arrive_and_wait();
  }

  ThreadRing& ring_;
  int rank_;
};

// Runs body(comm) on `ranks` threads, one communicator each, and waits for them.
inline void run_on_thread_ring(int ranks, const std::function<void(SlabCommunicator&)>& body) {
  ThreadRing ring(ranks);
  std::vector<std::jthread> threads;
  for (int r = 0; r < ranks; ++r)
    threads.emplace_back([&ring, &body, r] {
      ThreadRingCommunicator comm(ring, r);
      body(comm);
    });
}

}  // namespace pf::testing
