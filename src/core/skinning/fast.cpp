// Interim: the fast kernels are being written; until then they run the reference per thread.
#include "core/skinning/fast.h"

#include <algorithm>
#include <thread>

#include "core/skinning/reference.h"

namespace skin {
namespace {
template <class Fn>
void parallelFor(size_t n, int threads, Fn&& fn) {
  if (threads == 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (threads <= 1 || n < 4096) return fn(size_t(0), n);
  std::vector<std::thread> pool;
  size_t chunk = (n + threads - 1) / threads;
  for (int t = 1; t < threads; ++t) {
    size_t b = std::min(n, t * chunk), e = std::min(n, b + chunk);
    if (b < e) pool.emplace_back([&, b, e] { fn(b, e); });
  }
  fn(size_t(0), std::min(n, chunk));
  for (auto& th : pool) th.join();
}
}  // namespace

void skinLbs(const SkinningJob& job, const std::vector<glm::mat4>& m, int threads) {
  parallelFor(job.vertexCount, threads, [&](size_t b, size_t e) {
    for (size_t v = b; v < e; ++v) lbsVertex(job, m.data(), v);
  });
}
void skinDqs(const SkinningJob& job, const DqsPalette& p, int threads) {
  parallelFor(job.vertexCount, threads, [&](size_t b, size_t e) {
    for (size_t v = b; v < e; ++v) dqsVertex(job, p, v);
  });
}
}  // namespace skin
