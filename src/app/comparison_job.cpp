#include "app/comparison_job.h"

#include <chrono>

namespace skin::app {

ComparisonJob::ComparisonJob(Input input) : input_(std::move(input)) {
  // The viewer's cache is deferred (its method-data job makes what is missing, and a method
  // without its data draws as LBS meanwhile); one that is not (tests) makes it here, on this
  // job's thread, into the copy.
  input_.methodData.clearWanted();  // the viewer's own requests are its own; these are the job's
  thread_ = std::thread([this] { run(); });
}

ComparisonJob::~ComparisonJob() {
  cancel();
  wait();
}

void ComparisonJob::wait() {
  if (thread_.joinable()) thread_.join();
}

void ComparisonJob::run() {
  const auto start = std::chrono::steady_clock::now();
  if (!input_.comparer) input_.comparer = std::make_shared<const MethodComparer>(*input_.model, input_.draws);
  if (!cancelled())
    result_ = input_.comparer->compare(*input_.model, input_.draws, input_.pose, input_.key.request, &input_.methodData);
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  done_.store(true);
}

bool sameRequest(const ComparisonRequest& a, const ComparisonRequest& b) {
  return a.methods == b.methods && a.difference == b.difference && a.settings == b.settings && a.joint == b.joint;
}

}  // namespace skin::app
