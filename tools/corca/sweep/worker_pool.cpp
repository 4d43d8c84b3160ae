#include "tools/corca/sweep/worker_pool.h"

#include <algorithm>
#include <thread>
#include <vector>

namespace corca::cli {

void runWorkers(std::size_t count, int workers, const std::atomic<int>& stop,
                const std::function<bool(std::size_t task, int slot)>& work) {
  std::atomic<std::size_t> next{0};
  const auto worker = [&](int slot) {
    while (stop.load() == 0) {
      const std::size_t task = next++;
      if (task >= count || !work(task, slot)) return;
    }
  };
  std::vector<std::thread> threads;
  const std::size_t n = std::min(count, static_cast<std::size_t>(std::max(workers, 0)));
  for (std::size_t k = 0; k < n; ++k) threads.emplace_back(worker, static_cast<int>(k));
  for (std::thread& t : threads) t.join();
}

}  // namespace corca::cli
