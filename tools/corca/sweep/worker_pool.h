// Tasks 0..count-1 handed out in order to up to `workers` threads.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>

namespace corca::cli {

// `work(task, slot)` runs each task once on the worker numbered `slot` (0..workers-1, so a
// worker can own a resource such as a DDS domain). A worker stops taking tasks when `work`
// returns false or `stop` is nonzero; returns once every worker has stopped.
void runWorkers(std::size_t count, int workers, const std::atomic<int>& stop,
                const std::function<bool(std::size_t task, int slot)>& work);

}  // namespace corca::cli
