#include "eval/batch_runner.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "common/cancellation.h"
#include "sim/aero_callback.h"
#include "sim/model_perturbation.h"
#include "sim/mujoco_messages.h"

namespace tiltwing {

namespace {

// what a batch keeps of one run; the log itself is dropped (the worker reuses it)
void keep(const SimResult& r, const FlightJob& job, SampleRun* out) {
  out->status = r.status;
  out->message = r.message;
  out->metrics = r.metrics;
  out->tube = tubeExcursion(r.log, job.tube_min_speed_mps);
  out->trace_t.clear();
  out->trace_alt.clear();
  const size_t n = r.log.size();
  if (job.trace_hz <= 0 || n == 0) return;
  const double period = 1.0 / job.trace_hz;
  double next = r.log.t[0];
  for (size_t i = 0; i < n; ++i) {
    if (r.log.t[i] + 1e-9 >= next || i + 1 == n) {
      out->trace_t.push_back(static_cast<float>(r.log.t[i]));
      out->trace_alt.push_back(static_cast<float>(r.log.alt[i]));
      next += period;
    }
  }
}

}  // namespace

int workerCount(int requested, size_t work) {
  int n = requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
  n = std::max(n, 1);
  return static_cast<int>(std::min<size_t>(static_cast<size_t>(n), std::max<size_t>(work, 1)));
}

std::vector<std::vector<SampleRun>> flySamples(const FlightJob& job, const std::function<void(long, long)>& progress) {
  const std::vector<BatchSample>& samples = *job.samples;
  const long total = static_cast<long>(samples.size());
  std::vector<std::vector<SampleRun>> runs(job.designs.size(), std::vector<SampleRun>(samples.size()));
  if (total == 0) return runs;

  // one guard of each kind for the whole batch: MuJoCo's hooks and mjcb_passive stay installed
  // while workers come and go (each run still routes its own thread's messages and context)
  MujocoMessageGuard messages;
  AeroCallbackGuard callback(nullptr);

  std::atomic<long> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable finished;
  std::exception_ptr error;

  auto worker = [&] {
    try {
      Simulator sim(job.nominal, job.sim);
      SimResult result;  // reused: its log keeps its capacity across runs
      for (;;) {
        const long k = next.fetch_add(1);
        if (k >= total || stop.load()) break;
        throwIfCancelled("the batch's samples");  // and the simulator polls within each flight
        const BatchSample& s = samples[static_cast<size_t>(k)];
        applyPerturbation(job.nominal, s.perturbation, sim.plant());
        const AircraftParams plant = perturbParams(job.params, s.perturbation);
        for (size_t c = 0; c < job.designs.size(); ++c) {
          sim.run(*job.designs[c], plant, s.wind, &result);
          keep(result, job, &runs[c][static_cast<size_t>(k)]);
        }
        done.fetch_add(1);
        finished.notify_one();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      stop.store(true);
    }
    finished.notify_one();
  };

  const int n_threads = workerCount(job.threads, samples.size());
  std::vector<std::thread> pool;
  pool.reserve(static_cast<size_t>(n_threads));
  for (int i = 0; i < n_threads; ++i) pool.emplace_back(worker);
  {
    std::unique_lock<std::mutex> lock(mutex);
    while (done.load() < total && !stop.load()) {
      finished.wait_for(lock, std::chrono::milliseconds(200));
      if (progress) {
        lock.unlock();
        progress(done.load(), total);
        lock.lock();
      }
    }
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (progress) progress(done.load(), total);
  return runs;
}

}  // namespace tiltwing
