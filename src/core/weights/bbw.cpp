#include "core/weights/bbw.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <thread>

#include "core/weights/bbw_problem.h"

namespace skin::weights {

BbwResult bbwWeights(const Primitive& prim, const std::vector<Bone>& bones, int maxInfluences, const Progress& progress) {
  BbwResult r;
  const size_t nv = prim.vertexCount();
  r.weights.resize(nv);
  if (bones.empty() || nv == 0) return r;
  const BbwProblem problem = bbwProblem(prim, bones);
  const Topology& topo = problem.surface.topology;
  const std::vector<glm::vec3>& pts = problem.surface.points;
  const int n = static_cast<int>(topo.points());
  r.notes = problem.notes;
  r.islands = problem.islands;
  r.fallbackIslands = problem.fallbackIslands;
  const std::vector<int>& handleOf = problem.handleOf;
  const std::vector<char>& fallback = problem.fallback;

  // One factorisation of Q on the points no bone holds serves every bone's first solve.
  const BoxQp qp(problem.Q, problem.held());
  if (!qp.factored()) r.notes.push_back("the energy could not be factored: each bone starts from its handles alone");

  // Bones are independent: every thread takes the next unsolved one. Only the calling thread
  // reports progress (the callback need not be thread-safe); its answer stops every thread.
  const size_t boneCount = bones.size();
  std::atomic<bool> cancel{false};
  auto onAllThreads = [&](float from, float to, const std::function<void(size_t, const std::function<bool()>&)>& task) {
    std::atomic<size_t> next{0}, done{0};
    auto share = [&] { return from + (to - from) * static_cast<float>(done) / static_cast<float>(boneCount); };
    auto work = [&](bool reports) {
      const std::function<bool()> keepGoing = [&, reports] {
        if (reports && !cancel && progress && !progress(share())) cancel = true;
        return !cancel.load();
      };
      for (size_t k; !cancel && (k = next++) < boneCount;) {
        task(k, keepGoing);
        if (cancel) break;
        ++done;
        if (reports && progress && !progress(share())) cancel = true;
      }
    };
    const unsigned threads = std::min<unsigned>(std::max(1u, std::thread::hardware_concurrency()),
                                                static_cast<unsigned>(boneCount));
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, false);
    work(true);
    for (auto& th : pool) th.join();
  };

  // First every bone's start, the unconstrained minimiser (one back substitution each). Only
  // where it is above kBbwFreeAbove matters to the solve (the rest starts pinned at 0), so
  // that is all that is kept; its size is the bone's free set at first, which sets its cost.
  std::vector<std::vector<std::pair<int, double>>> starts(boneCount);
  onAllThreads(0.0f, 0.05f, [&](size_t b, const std::function<bool()>&) {
    const Eigen::VectorXd x = bbwBoneStart(problem, qp, b);
    for (int p = 0; p < n; ++p)
      if (x[p] > kBbwFreeAbove) starts[b].emplace_back(p, x[p]);
  });
  // The costliest bones first, so that the last one to finish is a cheap one: in point order,
  // the humanoid benchmark's two biggest (hips and a leg) came near the end and one core
  // finished them alone.
  std::vector<size_t> order(boneCount);
  for (size_t b = 0; b < boneCount; ++b) order[b] = b;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return starts[a].size() > starts[b].size(); });

  std::vector<std::vector<std::pair<int, double>>> perBone(boneCount);  // (point, weight) above 1e-4
  std::vector<int> iterations(boneCount, 0);
  std::vector<float> violation(boneCount, 0.0f);
  std::vector<char> failed(boneCount, 0), unconverged(boneCount, 0);
  if (!cancel)
    onAllThreads(0.05f, 1.0f, [&](size_t k, const std::function<bool()>& keepGoing) {
      const size_t b = order[k];
      Eigen::VectorXd start = Eigen::VectorXd::Zero(n);
      for (const auto& [p, v] : starts[b]) start[p] = v;
      const BoxQpSolution s = bbwBoneSolution(problem, qp, b, start, keepGoing);
      if (s.cancelled) return;
      iterations[b] = s.iterations;
      failed[b] = s.failed;
      unconverged[b] = !s.converged;
      for (int p = 0; p < n; ++p) {
        violation[b] = std::max<float>(violation[b], static_cast<float>(std::max(-s.x[p], s.x[p] - 1.0)));
        if (s.x[p] > 1e-4) perBone[b].emplace_back(p, s.x[p]);
      }
    });
  // The last bone may have been a worker's: say "all done" once, from here.
  if (!cancel && progress && !progress(1.0f)) cancel = true;
  if (cancel) {
    r.cancelled = true;
    r.notes.push_back("cancelled");
    return r;
  }

  std::vector<std::vector<std::pair<uint16_t, double>>> perPoint(n);
  for (size_t b = 0; b < boneCount; ++b) {
    if (failed[b]) r.notes.push_back("bone " + std::to_string(b) + ": the energy could not be factored");
    else if (unconverged[b])
      r.notes.push_back("bone " + std::to_string(b) + ": the active set did not settle in " + std::to_string(iterations[b]) +
                        " iterations");
    if (std::none_of(handleOf.begin(), handleOf.end(), [&](int h) { return h == static_cast<int>(b); }))
      r.notes.push_back("bone " + std::to_string(b) + " has no handle vertex of its own: it gets no weight");
    r.activeSetIterations = std::max(r.activeSetIterations, iterations[b]);
    r.worstBoundViolation = std::max(r.worstBoundViolation, violation[b]);
    for (const auto& [p, w] : perBone[b]) perPoint[p].emplace_back(static_cast<uint16_t>(bones[b].joint), w);
  }
  for (int p = 0; p < n; ++p) {
    paint::Influences list;
    for (const auto& [j, w] : perPoint[p]) list.push_back({j, static_cast<float>(w)});
    if (list.empty() || fallback[p]) {
      int nearest = 0;
      float best = 1e30f;
      for (size_t b = 0; b < boneCount; ++b)
        if (float d = distanceToBone(bones[b], pts[p]); d < best) {
          best = d;
          nearest = static_cast<int>(b);
        }
      list = {{static_cast<uint16_t>(bones[nearest].joint), 1.0f}};
      ++r.fallbackVertices;
    }
    keepLargest(list, maxInfluences);
    for (uint32_t v : topo.members[p]) r.weights[v] = list;
  }
  return r;
}

}  // namespace skin::weights
