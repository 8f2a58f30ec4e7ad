// The studio's evaluations on their worker threads (evaluation_jobs.hpp).
#include "evaluation_jobs.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <limits>
#include <thread>

namespace errand::studio {

namespace {

using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

}  // namespace

struct EvaluationJobs::Job {
  std::string id;
  std::string name;
  Json settings;  // how it runs (faults, scramble, seed): a page that follows it replays alike
  std::size_t total = 0;
  std::unique_ptr<CorpusEvaluation> evaluation;
  Clock::time_point started = Clock::now();
  std::atomic<bool> cancel{false};
  std::thread worker;

  mutable std::mutex mutex;  // guards what follows
  std::vector<Json> records;
  std::size_t succeeded = 0;
  std::size_t judged = 0;  // records that count (not trivial)
  std::string state = "running";  // running, finished, cancelled, failed
  std::string error;
  Json summary;  // once ended
  double seconds = 0.0;  // once ended

  bool running() const {
    std::lock_guard lock(mutex);
    return state == "running";
  }

  void work(const Corpus& corpus) {
    try {
      for (const auto& line : corpus.lines) {
        if (cancel) break;
        Json record = evaluation->evaluate(line);
        std::lock_guard lock(mutex);
        if (!record.value("trivial", false)) {
          ++judged;
          succeeded += record.value("ok", false) ? 1 : 0;
        }
        records.push_back(std::move(record));
      }
      end(cancel ? "cancelled" : "finished", "");
    } catch (const std::exception& failure) {
      end("failed", failure.what());
    } catch (...) {
      end("failed", "the evaluation stopped on an error that is not an exception");
    }
  }

  void end(std::string final_state, std::string why) noexcept {
    const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
    Json made;
    try {
      made = evaluation->summary(elapsed);
    } catch (...) {
      final_state = "failed";
      why = "the summary could not be made";
    }
    std::lock_guard lock(mutex);
    seconds = elapsed;
    summary = std::move(made);
    state = std::move(final_state);
    error = std::move(why);
  }

  Json status(std::size_t since) const {
    std::lock_guard lock(mutex);
    const double elapsed =
        state == "running" ? std::chrono::duration<double>(Clock::now() - started).count() : seconds;
    const std::size_t done = records.size();
    const double per_second = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
    Json body = {{"id", id},
                 {"name", name},
                 {"settings", settings},
                 {"status", state},
                 {"done", done},
                 {"total", total},
                 {"ok", succeeded},
                 {"judged", judged},
                 {"rate", judged == 0 ? Json(nullptr) : Json(static_cast<double>(succeeded) / static_cast<double>(judged))},
                 {"elapsed", elapsed},
                 {"per_second", per_second}};
    body["eta"] = state == "running" && per_second > 0 ? Json(static_cast<double>(total - done) / per_second) : Json(nullptr);
    Json fresh = Json::array();
    const std::size_t from = std::min(since, done);
    const std::size_t to = std::min(done, from + EvaluationJobs::records_per_answer);
    for (std::size_t i = from; i < to; ++i) fresh.push_back(records[i]);
    body["records"] = std::move(fresh);
    body["next"] = to;
    if (state != "running") body["summary"] = summary;
    if (!error.empty()) body["error"] = error;
    return body;
  }
};

EvaluationJobs::~EvaluationJobs() {
  std::vector<std::shared_ptr<Job>> all;
  {
    std::lock_guard lock(mutex_);
    for (auto& [id, job] : jobs_) all.push_back(job);
  }
  for (auto& job : all) {
    job->cancel = true;
    if (job->worker.joinable()) job->worker.join();
  }
}

Json EvaluationJobs::start(std::unique_ptr<CorpusEvaluation> evaluation, Corpus corpus, Json settings) {
  auto job = std::make_shared<Job>();
  job->name = corpus.name;
  job->settings = std::move(settings);
  job->total = corpus.lines.size();
  job->evaluation = std::move(evaluation);
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, other] : jobs_) {
      if (other->running()) throw EvaluationBusy(id);
    }
    job->id = "evaluation-" + std::to_string(next_++);
    jobs_[job->id] = job;
    order_.push_back(job->id);
  }
  // The job owns the lines from here on; the worker holds the job alive.
  try {
    job->worker = std::thread([job, lines = std::move(corpus)] { job->work(lines); });
  } catch (...) {
    // No thread: forget the job, or it would look running forever and refuse every other.
    std::lock_guard lock(mutex_);
    jobs_.erase(job->id);
    order_.erase(std::find(order_.begin(), order_.end(), job->id));
    throw;
  }
  {
    // Old jobs make room only for one that really started.
    std::lock_guard lock(mutex_);
    forget_old_locked();
  }
  return job->status(0);
}

Json EvaluationJobs::status(const std::string& id, std::size_t since) const { return find(id)->status(since); }

Json EvaluationJobs::cancel(const std::string& id) {
  auto job = find(id);
  job->cancel = true;
  return job->status(std::numeric_limits<std::size_t>::max());  // the progress, no records again
}

std::shared_ptr<EvaluationJobs::Job> EvaluationJobs::find(const std::string& id) const {
  std::lock_guard lock(mutex_);
  auto found = jobs_.find(id);
  if (found == jobs_.end()) throw std::out_of_range("no evaluation with id \"" + id + "\"");
  return found->second;
}

void EvaluationJobs::forget_old_locked() {
  while (order_.size() > kept_) {
    auto oldest = jobs_.find(order_.front());
    if (oldest->second->running()) break;
    if (oldest->second->worker.joinable()) oldest->second->worker.join();
    jobs_.erase(oldest);
    order_.pop_front();
  }
}

}  // namespace errand::studio
