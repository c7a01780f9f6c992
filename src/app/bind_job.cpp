#include "app/bind_job.h"

namespace skin::app {

BindJob::BindJob(Model model, weights::BindRequest request, std::string fileName)
    : model_(std::move(model)), request_(std::move(request)), fileName_(std::move(fileName)) {
  thread_ = std::thread([this] {
    result_.emplace(weights::computeBinding(
        model_, request_,
        [this](float share) {
          progress_.store(share);
          return !cancel_.load();
        },
        fileName_));
    done_.store(true);
  });
}

BindJob::~BindJob() {
  cancel_.store(true);
  if (thread_.joinable()) thread_.join();
}

}  // namespace skin::app
