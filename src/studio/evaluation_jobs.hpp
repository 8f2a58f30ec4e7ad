#pragma once
// The studio's evaluations: a corpus sent from the page, evaluated line by line on a worker
// thread while the page polls its progress (done / total, rate, elapsed, ETA, the running success
// rate) and the records that came in since it last asked. One evaluation runs at a time; the
// last few finished ones are kept for a page that comes back to them.

#include <chrono>
#include <cstddef>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "errand/studio/command_service.hpp"

namespace errand::studio {

// Another evaluation is still running; `id` says which.
struct EvaluationBusy : std::runtime_error {
  explicit EvaluationBusy(std::string running) : std::runtime_error("an evaluation is running"), id(std::move(running)) {}
  std::string id;
};

class EvaluationJobs {
 public:
  static constexpr std::size_t records_per_answer = 1000;

  explicit EvaluationJobs(std::size_t kept = 4) : kept_(kept) {}
  ~EvaluationJobs();  // cancels what runs and waits for it
  EvaluationJobs(const EvaluationJobs&) = delete;
  EvaluationJobs& operator=(const EvaluationJobs&) = delete;

  // Starts evaluating `corpus` with `evaluation` on a worker thread and returns the job's status;
  // `settings` (faults, scramble, seed) are echoed in every status. Throws EvaluationBusy while
  // another one runs.
  nlohmann::ordered_json start(std::unique_ptr<CorpusEvaluation> evaluation, Corpus corpus,
                               nlohmann::ordered_json settings = nlohmann::ordered_json::object());

  // The job's progress, and its records from index `since` on, at most `records_per_answer`
  // of them ("next" is where to ask from next time); with "summary" once it has ended. Throws
  // std::out_of_range for an unknown id.
  [[nodiscard]] nlohmann::ordered_json status(const std::string& id, std::size_t since) const;

  // Asks the job to stop after the line at hand; its records so far are kept.
  nlohmann::ordered_json cancel(const std::string& id);

 private:
  struct Job;
  std::shared_ptr<Job> find(const std::string& id) const;
  void forget_old_locked();

  std::size_t kept_;
  mutable std::mutex mutex_;  // guards jobs_, order_ and next_
  std::map<std::string, std::shared_ptr<Job>> jobs_;
  std::deque<std::string> order_;
  std::size_t next_ = 1;
};

}  // namespace errand::studio
