#include "errand/studio/studio_server.hpp"

#include <arpa/inet.h>
#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>

#include "errand/common/atomic_file.hpp"
#include "errand/common/error.hpp"
#include "errand/knowledge/knowledge_base.hpp"
#include "errand/studio/folder_revisions.hpp"
#include "errand/studio/map_image.hpp"
#include "errand/studio/static_files.hpp"
#include "errand/studio/world_json.hpp"
#include "evaluation_jobs.hpp"
#include "errand/world/room_categories.hpp"
#include "errand/world/world_folder.hpp"

namespace errand::studio {

namespace {

using nlohmann::json;
using namespace std::chrono_literals;

// Deeper JSON than any world needs: refusing it early keeps hostile bodies cheap.
constexpr int max_json_depth = 32;
// Longest command text accepted by /api/parse and /api/runs.
constexpr std::size_t max_command_length = 2000;
// The most lines one evaluation from the page takes, and the largest seed it takes.
constexpr std::size_t max_evaluation_lines = 100000;
constexpr std::uint64_t max_evaluation_seed = 1000000000;
// Finished runs kept for late followers; older ones are forgotten.
constexpr std::size_t kept_runs = 16;

// An HTTP error with a message for the caller; handlers throw it, the exception handler answers.
struct HttpError : std::runtime_error {
  HttpError(int code, const std::string& text, json details = json::object())
      : std::runtime_error(text), status(code), message(text), extra(std::move(details)) {}
  int status;
  std::string message;
  json extra;
};

void send_json(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_content(body.dump(), "application/json");
}

void send_error(httplib::Response& res, int status, const std::string& message, json extra = json::object()) {
  extra["error"] = message;
  send_json(res, status, extra);
}

// Parses a request body as JSON, with the depth limit; throws HttpError 400.
json parse_body(const httplib::Request& req) {
  if (req.body.empty()) throw HttpError{400, "the request body is empty; expected a JSON object"};
  json::parser_callback_t limit_depth = [](int depth, json::parse_event_t /*event*/, json& /*parsed*/) {
    if (depth > max_json_depth) {
      throw JsonShapeError("", "nested deeper than " + std::to_string(max_json_depth) + " levels");
    }
    return true;
  };
  try {
    return json::parse(req.body, limit_depth);
  } catch (const json::parse_error& error) {
    throw HttpError{400, std::string("malformed JSON: ") + error.what()};
  } catch (const JsonShapeError& error) {
    throw HttpError{400, error.what()};
  } catch (const json::exception& error) {
    // The parser's other refusal: a number no double holds (1e99999).
    throw HttpError{400, std::string("malformed JSON: ") + error.what()};
  }
}

// The "text" of a {"text": "..."} body, checked; `also` are the other fields the body may have.
std::string command_text(const json& body, std::initializer_list<std::string_view> also = {}) {
  if (!body.is_object()) throw HttpError{400, "expected an object {\"text\": \"...\"}"};
  for (const auto& item : body.items()) {
    if (item.key() != "text" && std::find(also.begin(), also.end(), item.key()) == also.end()) {
      throw HttpError{400, item.key() + ": unknown field"};
    }
  }
  if (!body.contains("text") || !body["text"].is_string()) throw HttpError{400, "text: expected a string"};
  std::string text = body["text"].get<std::string>();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw HttpError{400, "text: the command is empty"};
  if (text.size() > max_command_length) {
    throw HttpError{400, "text: longer than " + std::to_string(max_command_length) + " characters"};
  }
  return text;
}

// The optional fields of a request body, each checked the same way for /api/runs and
// /api/evaluations; a field of the wrong type is a 400 naming it.
void read_flag(const json& body, const char* key, bool& into) {
  if (!body.contains(key)) return;
  if (!body[key].is_boolean()) throw HttpError{400, std::string(key) + ": expected true or false"};
  into = body[key].get<bool>();
}

void read_faults(const json& body, std::string& into) {
  if (!body.contains("faults")) return;
  if (!body["faults"].is_string()) throw HttpError{400, "faults: expected a string (none, default or rough)"};
  into = body["faults"].get<std::string>();
}

template <typename Unsigned>
void read_unsigned(const json& body, const char* key, Unsigned& into,
                   std::uint64_t most = std::numeric_limits<std::uint64_t>::max()) {
  if (!body.contains(key)) return;
  if (!body[key].is_number_unsigned() || body[key].get<std::uint64_t>() > most) {
    throw HttpError{400, std::string(key) + ": expected a whole number " +
                             (most == std::numeric_limits<std::uint64_t>::max() ? std::string("of 0 or more")
                                                                                 : "from 0 to " + std::to_string(most))};
  }
  into = static_cast<Unsigned>(body[key].get<std::uint64_t>());
}

// The run options of a POST /api/runs body: judge (bool), expected (frames), faults (string),
// scramble (bool), seed (unsigned integer).
RunOptions run_options(const json& body) {
  RunOptions options;
  read_flag(body, "judge", options.judge);
  read_flag(body, "scramble", options.scramble);
  read_faults(body, options.faults);
  read_unsigned(body, "seed", options.seed);
  if (body.contains("expected")) {
    if (!body["expected"].is_array()) throw HttpError{400, "expected: expected a list of frames"};
    options.expected = body["expected"];
  }
  return options;
}

// A POST /api/evaluations body: corpus (the JSON-lines text), and optionally name, faults,
// scramble, seed and limit (the first N lines).
struct EvaluationRequest {
  std::string name;  // the corpus file's, in the errors about its lines
  std::string text;  // its JSON lines, read once the evaluation says what a line must be
  std::size_t limit = 0;
  EvaluationOptions options;
};

// The corpus's non-blank lines, at most `limit` of them (0: all) and at most one more than an
// evaluation may have: counted before any is parsed.
std::size_t count_commands(std::string_view text, std::size_t limit) {
  const std::size_t most = limit == 0 ? max_evaluation_lines + 1 : limit;
  std::size_t lines = 0;
  for (std::size_t start = 0; start < text.size() && lines < most;) {
    auto end = std::min(text.find('\n', start), text.size());
    if (text.substr(start, end - start).find_first_not_of(" \t\r") != std::string_view::npos) ++lines;
    start = end + 1;
  }
  return lines;
}

EvaluationRequest evaluation_request(const json& body) {
  if (!body.is_object()) throw HttpError{400, "expected an object {\"corpus\": \"<JSON lines>\", ...}"};
  static const std::initializer_list<std::string_view> fields = {"corpus", "name", "faults", "scramble", "seed", "limit"};
  for (const auto& item : body.items()) {
    if (std::find(fields.begin(), fields.end(), item.key()) == fields.end()) throw HttpError{400, item.key() + ": unknown field"};
  }
  if (!body.contains("corpus") || !body["corpus"].is_string()) {
    throw HttpError{400, "corpus: expected the corpus's JSON lines as a string"};
  }
  EvaluationRequest request;
  std::string name = "corpus";
  if (body.contains("name")) {
    if (!body["name"].is_string() || body["name"].get<std::string>().size() > 255) {
      throw HttpError{400, "name: expected the corpus file's name (a string of at most 255 characters)"};
    }
    if (!body["name"].get<std::string>().empty()) name = body["name"].get<std::string>();
  }
  std::size_t limit = 0;
  read_unsigned(body, "limit", limit);
  read_faults(body, request.options.faults);
  read_flag(body, "scramble", request.options.scramble);
  // Each line's seed is seed * 1000003 + its number: kept below 2^53 so the page's replay
  // (JavaScript numbers) sends it back exactly.
  read_unsigned(body, "seed", request.options.seed, max_evaluation_seed);
  request.name = name;
  request.text = body["corpus"].get<std::string>();
  request.limit = limit;
  const std::size_t lines = count_commands(request.text, limit);
  if (lines == 0) throw HttpError{400, "corpus: no lines to evaluate (the file is empty or blank)"};
  if (lines > max_evaluation_lines) {
    throw HttpError{400, "corpus: more than " + std::to_string(max_evaluation_lines) +
                             " lines; evaluate it in parts (\"limit\") or with errand eval run"};
  }
  return request;
}

// Compares without leaking, through timing, how much of the token was right.
bool same_secret(const std::string& given, const std::string& expected) {
  unsigned char difference = given.size() == expected.size() ? 0 : 1;
  for (std::size_t i = 0; i < given.size(); ++i) {
    difference |= static_cast<unsigned char>(given[i] ^ expected[i % expected.size()]);
  }
  return difference == 0;
}

// The host part of a Host header: "127.0.0.1:8080" -> "127.0.0.1", "[::1]:80" -> "::1".
std::string host_of(const std::string& header) {
  if (!header.empty() && header.front() == '[') {
    auto close = header.find(']');
    return close == std::string::npos ? header : header.substr(1, close - 1);
  }
  return header.substr(0, header.find(':'));
}

// One command being carried out, or carried out already: the events it emitted so far, which
// any number of followers read from the start or from where they left off.
struct Run {
  std::string id;
  std::string text;
  RunOptions options;
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<json> events;  // {"id", "type", "data"}
  bool finished = false;
  std::string status = "running";  // running, finished, failed, cancelled
  std::atomic<bool> cancel{false};
  std::thread worker;

  void emit(RunEvent event) {
    {
      std::lock_guard lock(mutex);
      events.push_back({{"id", events.size()}, {"type", std::move(event.type)}, {"data", std::move(event.data)}});
    }
    changed.notify_all();
  }

  void finish(std::string final_status) {
    {
      std::lock_guard lock(mutex);
      status = std::move(final_status);
      finished = true;
    }
    changed.notify_all();
  }

  json summary() {
    std::lock_guard lock(mutex);
    return {{"id", id}, {"text", text}, {"status", status}, {"events", events.size()},
            {"events_url", "/api/runs/" + id + "/events"}};
  }
};

std::string sse_frame(const json& event) {
  return "id: " + std::to_string(event["id"].get<std::size_t>()) + "\nevent: " + event["type"].get<std::string>() +
         "\ndata: " + event["data"].dump() + "\n\n";
}

}  // namespace

bool is_loopback_host(const std::string& host) {
  if (host == "localhost" || host == "::1" || host == "[::1]") return true;
  in_addr address{};
  if (inet_pton(AF_INET, host.c_str(), &address) == 1) {
    return (ntohl(address.s_addr) >> 24) == 127;
  }
  return false;
}

struct StudioServer::Impl {
  StudioOptions options;
  std::unique_ptr<CommandService> commands;
  httplib::Server http;
  int bound_port = -1;

  std::mutex world_mutex;  // guards loaded, revisions and outside_problem
  world::LoadedWorld loaded;
  FolderRevisions revisions;
  std::string outside_problem;  // why the folder, edited outside, could not be loaded again

  std::mutex runs_mutex;  // guards runs, run_order, next_run and streams
  std::map<std::string, std::shared_ptr<Run>> runs;
  std::deque<std::string> run_order;
  std::uint64_t next_run = 1;
  std::size_t streams = 0;
  std::atomic<bool> stopping{false};

  EvaluationJobs evaluations;  // its own lock; declared last so it stops first

  Impl(StudioOptions opts, std::unique_ptr<CommandService> service)
      : options(std::move(opts)),
        commands(std::move(service)),
        loaded(world::load_world(options.world_dir)),
        revisions(options.world_dir) {
    configure();
  }

  ~Impl() {
    stop();
    std::vector<std::shared_ptr<Run>> all;
    {
      std::lock_guard lock(runs_mutex);
      for (auto& [id, run] : runs) all.push_back(run);
    }
    for (auto& run : all) {
      run->cancel = true;
      if (run->worker.joinable()) run->worker.join();
    }
  }

  void stop() {
    stopping = true;
    {
      std::lock_guard lock(runs_mutex);
      for (auto& [id, run] : runs) run->changed.notify_all();
    }
    http.stop();
  }

  // ---- Routing -------------------------------------------------------------------------------

  void configure() {
    const std::size_t threads = options.threads;
    http.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
    http.set_payload_max_length(options.max_body_bytes);
    http.set_keep_alive_timeout(2);
    http.set_read_timeout(10);
    http.set_write_timeout(10);

    http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      return check_request(req, res);
    });
    http.set_error_handler([this](const httplib::Request& req, httplib::Response& res) { describe_error(req, res); });
    http.set_exception_handler([](const httplib::Request& /*req*/, httplib::Response& res, std::exception_ptr error) {
      answer_exception(res, error);
    });

    http.Get("/api/status", [this](const httplib::Request&, httplib::Response& res) { get_status(res); });
    http.Get("/api/world", [this](const httplib::Request&, httplib::Response& res) { get_world(res); });
    http.Put("/api/world", [this](const httplib::Request& req, httplib::Response& res) { put_world(req, res); });
    http.Post("/api/rooms/merge", [this](const httplib::Request& req, httplib::Response& res) { merge_rooms(req, res); });
    http.Post("/api/rooms/split", [this](const httplib::Request& req, httplib::Response& res) { split_room(req, res); });
    http.Post("/api/world/validate",
              [this](const httplib::Request& req, httplib::Response& res) { validate_world(req, res); });
    http.Get("/api/map", [this](const httplib::Request&, httplib::Response& res) { get_map(res); });
    http.Get("/api/map.png", [this](const httplib::Request&, httplib::Response& res) { get_map_image(res); });
    http.Get("/api/categories", [this](const httplib::Request&, httplib::Response& res) { get_categories(res); });
    http.Post("/api/parse", [this](const httplib::Request& req, httplib::Response& res) { parse_command(req, res); });
    http.Post("/api/runs", [this](const httplib::Request& req, httplib::Response& res) { start_run(req, res); });
    http.Get(R"(/api/runs/([A-Za-z0-9_-]+))",
             [this](const httplib::Request& req, httplib::Response& res) { get_run(req, res); });
    http.Post(R"(/api/runs/([A-Za-z0-9_-]+)/cancel)",
              [this](const httplib::Request& req, httplib::Response& res) { cancel_run(req, res); });
    http.Get(R"(/api/runs/([A-Za-z0-9_-]+)/events)",
             [this](const httplib::Request& req, httplib::Response& res) { follow_run(req, res); });
    http.Post("/api/evaluations",
              [this](const httplib::Request& req, httplib::Response& res) { start_evaluation(req, res); });
    http.Get(R"(/api/evaluations/([A-Za-z0-9_-]+))",
             [this](const httplib::Request& req, httplib::Response& res) { get_evaluation(req, res); });
    http.Post(R"(/api/evaluations/([A-Za-z0-9_-]+)/cancel)",
              [this](const httplib::Request& req, httplib::Response& res) { cancel_evaluation(req, res); });
    http.Get(R"(/api/.*)", [](const httplib::Request& req, httplib::Response& res) {
      send_error(res, 404, "no such API route: " + req.path);
    });
    http.Get(R"(/.*)", [this](const httplib::Request& req, httplib::Response& res) { get_static(req, res); });
  }

  // Authentication, the Host header and the body's type, before any route runs.
  httplib::Server::HandlerResponse check_request(const httplib::Request& req, httplib::Response& res) {
    using Result = httplib::Server::HandlerResponse;
    const bool api = req.path.rfind("/api/", 0) == 0 || req.path == "/api";
    // Without a token the loopback address is the only protection, and a web page elsewhere
    // could reach it through DNS rebinding: only requests that name a loopback host pass.
    if (options.token.empty() && !is_loopback_host(host_of(req.get_header_value("Host")))) {
      send_error(res, 403, "the studio only answers requests addressed to this machine (Host header: \"" +
                               req.get_header_value("Host") + "\")");
      return Result::Handled;
    }
    if (!api) return Result::Unhandled;
    if (!options.token.empty()) {
      const std::string header = req.get_header_value("Authorization");
      const std::string prefix = "Bearer ";
      if (header.rfind(prefix, 0) != 0 || !same_secret(header.substr(prefix.size()), options.token)) {
        res.set_header("WWW-Authenticate", "Bearer");
        send_error(res, 401, header.empty() ? "this studio needs a token: send \"Authorization: Bearer <token>\""
                                            : "the token is wrong");
        return Result::Handled;
      }
    }
    if (req.method == "PUT" || req.method == "POST") {
      // Also stops cross-site form posts: a JSON content type cannot be sent without CORS.
      // The body is not read yet here: judge by the headers.
      const std::string type = req.get_header_value("Content-Type");
      const std::string length = req.get_header_value("Content-Length");
      const bool has_body = req.has_header("Transfer-Encoding") || (!length.empty() && length != "0");
      if ((has_body || !type.empty()) && type.rfind("application/json", 0) != 0) {
        send_error(res, 415, "send the body as application/json (got \"" + type + "\")");
        return Result::Handled;
      }
    }
    return Result::Unhandled;
  }

  void describe_error(const httplib::Request& req, httplib::Response& res) const {
    if (!res.body.empty()) return;
    if (res.status == 413) {
      send_error(res, 413, "the request body is larger than the limit of " + std::to_string(options.max_body_bytes) +
                               " bytes");
    } else if (res.status == 404) {
      send_error(res, 404, "not found: " + req.path);
    } else if (res.status == 405) {
      send_error(res, 405, req.method + " is not allowed on " + req.path);
    } else {
      send_error(res, res.status, "the request failed with HTTP status " + std::to_string(res.status));
    }
  }

  static void answer_exception(httplib::Response& res, const std::exception_ptr& error) {
    try {
      std::rethrow_exception(error);
    } catch (const HttpError& http_error) {
      send_error(res, http_error.status, http_error.message, http_error.extra);
    } catch (const JsonShapeError& shape) {
      send_error(res, 400, shape.what(), {{"path", shape.path()}});
    } catch (const LoadError& load) {
      send_error(res, 400, load.what());
    } catch (const std::exception& other) {
      send_error(res, 500, std::string("internal error: ") + other.what());
    } catch (...) {
      send_error(res, 500, "internal error");
    }
  }

  // ---- World ---------------------------------------------------------------------------------

  // An edit made outside the studio (an editor on semantic.yaml, a new map) is a revision of its
  // own: the world is loaded again, and tabs that loaded the old one cannot save over it. A
  // folder that no longer loads keeps the last good world and says why.
  void notice_outside_edits_locked() {
    if (!revisions.changed_outside()) return;
    try {
      loaded = world::load_world(options.world_dir);
      outside_problem.clear();
    } catch (const std::exception& error) {
      outside_problem = std::string("the world folder was changed outside the studio and does not load: ") + error.what();
    }
  }

  // While the folder, changed outside, does not load, the studio's world is older than the
  // folder: saving it would write over the other person's work.
  void refuse_while_the_folder_does_not_load_locked() const {
    if (outside_problem.empty()) return;
    throw HttpError{409, "not saved: " + outside_problem + "; fix the folder (the studio reloads it by itself), then edit again",
                    {{"revision", revisions.revision()}}};
  }

  void get_status(httplib::Response& res) {
    std::lock_guard lock(world_mutex);
    notice_outside_edits_locked();
    json status = {{"world", loaded.world.semantic().name},
                   {"revision", revisions.revision()},
                   {"commands", commands != nullptr},
                   {"auth", !options.token.empty()}};
    if (!outside_problem.empty()) status["outside_problem"] = outside_problem;
    if (!revisions.write_problem().empty()) {
      status["revision_not_kept"] = "the revision cannot be kept in the folder, so it starts again at 1 after a restart: " +
                                    revisions.write_problem();
    }
    send_json(res, 200, status);
  }

  json world_body_locked() const {
    json body = to_json(loaded.world.semantic());
    body["revision"] = revisions.revision();
    body["diagnostics"] = to_json(world::validate(loaded.world.semantic(), loaded.knowledge.get()));
    body["suggestions"] = suggestions_json(loaded.world);
    return body;
  }

  // What kind of room each room looks like from its furniture (world/room_categories.hpp).
  static json suggestions_json(const world::World& world) {
    json list = json::array();
    for (const auto& suggestion : world::suggest_room_categories(world)) {
      list.push_back({{"room", suggestion.room}, {"category", suggestion.category}, {"because", suggestion.because}});
    }
    return list;
  }

  void get_world(httplib::Response& res) {
    std::lock_guard lock(world_mutex);
    notice_outside_edits_locked();
    send_json(res, 200, world_body_locked());
  }

  static std::uint64_t base_revision(const json& body) {
    if (!body.is_object()) throw HttpError{400, "expected an object with \"revision\" and the semantic layers"};
    if (!body.contains("revision")) {
      throw HttpError{400, "revision: missing; send the revision the edit started from (GET /api/world)"};
    }
    const json& value = body["revision"];
    if (!value.is_number_unsigned()) throw HttpError{400, "revision: expected a whole number"};
    return value.get<std::uint64_t>();
  }

  // Replaces the semantic layers when the edit started from the current revision and the result
  // has no validation errors; writes semantic.yaml atomically before answering.
  void put_world(const httplib::Request& req, httplib::Response& res) {
    json body = parse_body(req);
    std::uint64_t from = base_revision(body);
    world::SemanticMap map = semantic_map_from_json(body, {"revision", "diagnostics", "grid_edits", "suggestions"});
    std::lock_guard lock(world_mutex);
    notice_outside_edits_locked();
    const std::uint64_t revision = revisions.revision();
    refuse_while_the_folder_does_not_load_locked();
    if (from != revision) {
      throw HttpError{409,
                      "the world was saved by someone else since you loaded it (your revision " + std::to_string(from) +
                          ", now " + std::to_string(revision) + "); reload to see their changes, then edit again",
                      {{"revision", revision}}};
    }
    world::OccupancyGrid grid = loaded.world.grid();
    if (body.contains("grid_edits")) apply_grid_edits(body["grid_edits"], grid);
    const bool painted = body.contains("grid_edits") && body["grid_edits"].is_array() && !body["grid_edits"].empty();
    world::World updated(std::move(map), std::move(grid), loaded.knowledge);
    auto diagnostics = updated.validate();
    if (has_errors(diagnostics)) {
      throw HttpError{422, "not saved: the world has errors; each one names its entity",
                      {{"diagnostics", to_json(diagnostics)}, {"revision", revision}}};
    }
    // The folder may have changed while the edit was checked: look once more, right before writing.
    notice_outside_edits_locked();
    refuse_while_the_folder_does_not_load_locked();
    if (revisions.revision() != revision) {
      throw HttpError{409, "not saved: the world folder changed outside the studio just now; reload to see it",
                      {{"revision", revisions.revision()}}};
    }
    world::WorldSaveOptions save;
    save.keep_map = !painted;  // a map being rewritten by someone else is left to them
    std::string written = world::save_world(options.world_dir, updated, save);
    loaded.world = std::move(updated);
    send_json(res, 200, {{"revision", revisions.saved(written)}, {"diagnostics", to_json(diagnostics)}});
  }

  // `grid_edits`: strokes painted on the occupancy grid, oldest first, each
  // {"state": "free" | "occupied" | "unknown", "cells": [x0, y0, x1, y1, ...]} with cells counted
  // from the map's lower-left corner (the rows of map.yaml's image bottom up).
  static void apply_grid_edits(const json& edits, world::OccupancyGrid& grid) {
    if (!edits.is_array()) throw HttpError{400, "grid_edits: expected a list of {state, cells}"};
    for (std::size_t i = 0; i < edits.size(); ++i) {
      std::string where = "grid_edits[" + std::to_string(i) + "]";
      const json& edit = edits[i];
      if (!edit.is_object() || !edit.contains("state") || !edit.contains("cells") || edit.size() != 2) {
        throw HttpError{400, where + ": expected {\"state\", \"cells\"}"};
      }
      const json& state_name = edit["state"];
      world::CellState state = world::CellState::unknown;
      if (state_name == "free") state = world::CellState::free;
      else if (state_name == "occupied") state = world::CellState::occupied;
      else if (state_name != "unknown") throw HttpError{400, where + ".state: expected \"free\", \"occupied\" or \"unknown\""};
      const json& cells = edit["cells"];
      if (!cells.is_array() || cells.size() % 2 != 0) {
        throw HttpError{400, where + ".cells: expected a list of x, y pairs"};
      }
      for (std::size_t k = 0; k < cells.size(); k += 2) {
        const json& x = cells[k];
        const json& y = cells[k + 1];
        if (!x.is_number_unsigned() || !y.is_number_unsigned() || x.get<std::uint64_t>() >= grid.width() ||
            y.get<std::uint64_t>() >= grid.height()) {
          throw HttpError{400, where + ".cells[" + std::to_string(k) + "]: expected a cell of the " +
                                   std::to_string(grid.width()) + " x " + std::to_string(grid.height()) + " grid"};
        }
        grid.set_state({x.get<std::size_t>(), y.get<std::size_t>()}, state);
      }
    }
  }

  // ---- Room edits: the geometry behind the page's Merge and Split --------------------------

  // A room's outline as the page sends it: at most max_outline_corners corners, each within
  // world::max_coordinate of the map's origin (points_from_json refuses the rest).
  static constexpr std::size_t max_outline_corners = 5000;

  static world::Polygon outline_of(const json& body, const char* key) {
    if (!body.is_object() || !body.contains(key)) throw HttpError{400, std::string(key) + ": missing"};
    if (body[key].is_array() && body[key].size() > max_outline_corners) {
      throw HttpError{400, std::string(key) + ": more than " + std::to_string(max_outline_corners) + " corners"};
    }
    return points_from_json(body[key], key);  // corners beyond world::max_coordinate are refused there
  }

  // Union and cut need rooms that are proper polygons; the page may hold a room that is not yet.
  static void require_simple(const world::Polygon& outline, const char* which) {
    if (!world::is_simple(outline)) {
      throw HttpError{422, std::string(which) + ": this room's outline crosses itself or has no area; fix its corners first"};
    }
  }

  // {"a": outline, "b": outline} -> {"outline": the room covering both}; 422 when they do not
  // share a wall.
  void merge_rooms(const httplib::Request& req, httplib::Response& res) {
    json body = parse_body(req);
    world::Polygon a = outline_of(body, "a");
    world::Polygon b = outline_of(body, "b");
    require_simple(a, "a");
    require_simple(b, "b");
    auto merged = world::merge_outlines(a, b);
    if (!merged) throw HttpError{422, "these rooms share no wall: only rooms side by side can be merged"};
    send_json(res, 200, {{"outline", to_json(*merged)}});
  }

  // {"outline": outline, "from": {x, y}, "to": {x, y}} -> {"left", "right", "passage"}; 422 when
  // the line misses the room or cuts it in more than two.
  void split_room(const httplib::Request& req, httplib::Response& res) {
    json body = parse_body(req);
    world::Point2 ends[2];
    for (int i = 0; i < 2; ++i) {
      const char* key = i == 0 ? "from" : "to";
      if (!body.is_object() || !body.contains(key)) throw HttpError{400, std::string(key) + ": missing"};
      ends[i] = point_from_json(body[key], key);
    }
    world::Polygon outline = outline_of(body, "outline");
    require_simple(outline, "outline");
    auto split = world::split_outline(outline, ends[0], ends[1]);
    if (!split) throw HttpError{422, "this line does not cut the room in two: draw it across the room, from wall to wall"};
    send_json(res, 200, {{"left", to_json(split->left)}, {"right", to_json(split->right)}, {"passage", to_json(split->passage)}});
  }

  void validate_world(const httplib::Request& req, httplib::Response& res) {
    json body = parse_body(req);
    world::SemanticMap map = semantic_map_from_json(body, {"revision", "diagnostics", "grid_edits", "suggestions"});
    std::lock_guard lock(world_mutex);
    world::World edited(std::move(map), {}, loaded.knowledge);
    send_json(res, 200, {{"diagnostics", to_json(edited.validate())}, {"suggestions", suggestions_json(edited)}});
  }

  void get_map(httplib::Response& res) {
    std::lock_guard lock(world_mutex);
    notice_outside_edits_locked();
    const auto& grid = loaded.world.grid();
    send_json(res, 200,
              {{"width", grid.width()},
               {"height", grid.height()},
               {"resolution", grid.resolution()},
               {"origin", {{"x", grid.origin().x}, {"y", grid.origin().y}, {"yaw", grid.origin().yaw}}},
               {"image", "/api/map.png"}});
  }

  void get_map_image(httplib::Response& res) {
    std::string png;
    {
      std::lock_guard lock(world_mutex);
      png = render_map_png(loaded.world.grid());
    }
    res.set_header("Cache-Control", "no-cache");
    res.set_content(png, "image/png");
  }

  void get_categories(httplib::Response& res) {
    std::lock_guard lock(world_mutex);
    json list = json::array();
    if (loaded.knowledge) {
      const auto& kb = *loaded.knowledge;
      for (knowledge::CategoryId id = 0; id < kb.size(); ++id) {
        json ancestors = json::array();
        for (auto ancestor : kb.ancestors(id)) ancestors.push_back(kb.name(ancestor));
        list.push_back({{"name", kb.name(id)}, {"singular", kb.singular(id)}, {"ancestors", ancestors}});
      }
    }
    send_json(res, 200, {{"categories", list}});
  }

  // ---- Commands ------------------------------------------------------------------------------

  void require_commands() const {
    if (!commands) throw HttpError{503, "this studio has no robot to run commands on"};
  }

  void parse_command(const httplib::Request& req, httplib::Response& res) {
    std::string text = command_text(parse_body(req));
    require_commands();
    world::World snapshot = world_snapshot();
    send_json(res, 200, commands->parse(text, snapshot));
  }

  world::World world_snapshot() {
    std::lock_guard lock(world_mutex);
    return loaded.world;
  }

  // The robot is one: a second command while one runs is refused rather than queued, so the page
  // never shows a robot doing two things.
  void start_run(const httplib::Request& req, httplib::Response& res) {
    json body = parse_body(req);
    std::string text = command_text(body, {"judge", "expected", "faults", "scramble", "seed"});
    RunOptions options = run_options(body);
    require_commands();
    try {
      commands->check(options);
    } catch (const std::invalid_argument& error) {
      throw HttpError{400, error.what()};
    }
    auto run = std::make_shared<Run>();
    run->text = text;
    run->options = std::move(options);
    {
      std::lock_guard lock(runs_mutex);
      if (stopping) throw HttpError{503, "the studio is shutting down"};
      for (auto& [id, other] : runs) {
        std::lock_guard run_lock(other->mutex);
        if (!other->finished) {
          throw HttpError{409, "the robot is still carrying out run " + id + " (\"" + other->text + "\")",
                          {{"run", id}}};
        }
      }
      run->id = "run-" + std::to_string(next_run++);
      runs[run->id] = run;
      run_order.push_back(run->id);
      forget_old_runs_locked();
    }
    world::World snapshot = world_snapshot();
    run->worker = std::thread([this, run, snapshot = std::move(snapshot)] { carry_out(*run, snapshot); });
    send_json(res, 202, run->summary());
  }

  void carry_out(Run& run, const world::World& snapshot) {
    try {
      json report = commands->run(run.text, snapshot, run.options, [&run](RunEvent event) { run.emit(std::move(event)); },
                                  run.cancel);
      const bool cancelled = run.cancel.load();
      run.emit({"end", {{"status", cancelled ? "cancelled" : "finished"}, {"report", report}}});
      run.finish(cancelled ? "cancelled" : "finished");
    } catch (const std::exception& error) {
      run.emit({"end", {{"status", "failed"}, {"error", error.what()}}});
      run.finish("failed");
    }
  }

  void forget_old_runs_locked() {
    while (run_order.size() > kept_runs) {
      auto oldest = runs.find(run_order.front());
      bool finished = false;
      {
        std::lock_guard lock(oldest->second->mutex);
        finished = oldest->second->finished;
      }
      if (!finished) break;
      if (oldest->second->worker.joinable()) oldest->second->worker.join();
      runs.erase(oldest);
      run_order.pop_front();
    }
  }

  std::shared_ptr<Run> find_run(const std::string& id) {
    std::lock_guard lock(runs_mutex);
    auto found = runs.find(id);
    if (found == runs.end()) throw HttpError{404, "no run with id \"" + id + "\""};
    return found->second;
  }

  void get_run(const httplib::Request& req, httplib::Response& res) {
    auto run = find_run(req.matches[1]);
    json body = run->summary();
    std::lock_guard lock(run->mutex);
    body["log"] = run->events;
    send_json(res, 200, body);
  }

  void cancel_run(const httplib::Request& req, httplib::Response& res) {
    auto run = find_run(req.matches[1]);
    run->cancel = true;
    send_json(res, 202, run->summary());
  }

  // Server-sent events: every event of the run from the start (or after Last-Event-ID), then the
  // new ones as they come, until the run ends or the studio stops.
  void follow_run(const httplib::Request& req, httplib::Response& res) {
    auto run = find_run(req.matches[1]);
    auto next = std::make_shared<std::size_t>(0);
    if (req.has_header("Last-Event-ID")) {
      const std::string last = req.get_header_value("Last-Event-ID");
      try {
        *next = static_cast<std::size_t>(std::stoull(last)) + 1;
      } catch (const std::exception&) {
        throw HttpError{400, "Last-Event-ID: expected an event number, got \"" + last + "\""};
      }
    }
    {
      std::lock_guard lock(runs_mutex);
      if (streams >= options.max_event_streams) {
        throw HttpError{503, "too many live event streams (" + std::to_string(streams) + "); close one"};
      }
      ++streams;
    }
    res.set_header("Cache-Control", "no-cache");
    res.set_header("X-Accel-Buffering", "no");
    auto idle = std::make_shared<int>(0);
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, run, next, idle](std::size_t /*offset*/, httplib::DataSink& sink) {
          std::vector<json> fresh;
          bool finished = false;
          {
            std::unique_lock lock(run->mutex);
            run->changed.wait_for(lock, 200ms, [&] { return *next < run->events.size() || run->finished || stopping; });
            for (; *next < run->events.size(); ++*next) fresh.push_back(run->events[*next]);
            finished = run->finished;
          }
          for (const auto& event : fresh) {
            std::string frame = sse_frame(event);
            if (!sink.write(frame.data(), frame.size())) return false;
          }
          if (fresh.empty() && ++*idle >= 50) {  // a comment every ~10 s keeps proxies from timing out
            *idle = 0;
            static const std::string keep_alive = ": still running\n\n";
            if (!sink.write(keep_alive.data(), keep_alive.size())) return false;
          }
          if ((finished && fresh.empty()) || stopping) sink.done();
          return true;
        },
        [this](bool /*success*/) {
          std::lock_guard lock(runs_mutex);
          --streams;
        });
  }

  // ---- Evaluations --------------------------------------------------------------------------

  static void send_ordered(httplib::Response& res, int status, const nlohmann::ordered_json& body) {
    res.status = status;
    res.set_content(body.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace), "application/json");
  }

  // A corpus evaluated as `errand eval run` evaluates one, in the world as it is now; the page
  // polls GET /api/evaluations/ID?since=N for its progress and records.
  void start_evaluation(const httplib::Request& req, httplib::Response& res) {
    EvaluationRequest request = evaluation_request(parse_body(req));
    require_commands();
    if (stopping) throw HttpError{503, "the studio is shutting down"};
    std::unique_ptr<CorpusEvaluation> evaluation;
    try {
      evaluation = commands->evaluate_corpus(world_snapshot(), request.options);
    } catch (const std::invalid_argument& error) {
      throw HttpError{400, error.what()};
    }
    CorpusShape shape = evaluation->line_shape();
    shape.limit = request.limit;
    Corpus corpus;
    try {
      corpus = read_corpus_text(request.name, request.text, shape);
    } catch (const LoadError& bad_line) {
      throw HttpError{400, "corpus: " + bad_line.where().to_string() + ": " + bad_line.reason()};
    }
    try {
      nlohmann::ordered_json settings = {{"faults", request.options.faults},
                                         {"scramble", request.options.scramble},
                                         {"seed", request.options.seed}};
      send_ordered(res, 202, evaluations.start(std::move(evaluation), std::move(corpus), std::move(settings)));
    } catch (const EvaluationBusy& busy) {
      throw HttpError{409, "evaluation " + busy.id + " is still running; stop it or wait for it", {{"evaluation", busy.id}}};
    }
  }

  void get_evaluation(const httplib::Request& req, httplib::Response& res) {
    std::size_t since = 0;
    if (req.has_param("since")) {
      const std::string given = req.get_param_value("since");
      if (given.empty() || given.size() > 18 || given.find_first_not_of("0123456789") != std::string::npos) {
        throw HttpError{400, "since: expected a record number, got \"" + given + "\""};
      }
      since = static_cast<std::size_t>(std::stoull(given));
    }
    try {
      send_ordered(res, 200, evaluations.status(req.matches[1], since));
    } catch (const std::out_of_range& unknown) {
      throw HttpError{404, unknown.what()};
    }
  }

  void cancel_evaluation(const httplib::Request& req, httplib::Response& res) {
    try {
      send_ordered(res, 202, evaluations.cancel(req.matches[1]));
    } catch (const std::out_of_range& unknown) {
      throw HttpError{404, unknown.what()};
    }
  }

  // ---- The page ------------------------------------------------------------------------------

  void get_static(const httplib::Request& req, httplib::Response& res) const {
    if (options.static_dir.empty()) {
      send_error(res, 404, "this studio serves no page (no front end folder); the API is under /api/");
      return;
    }
    auto file = resolve_static_file(options.static_dir, req.path);
    if (!file) {
      send_error(res, 404, "not found: " + req.path);
      return;
    }
    res.set_header("Cache-Control", "no-cache");
    res.set_header("X-Content-Type-Options", "nosniff");
    res.set_content(errand::read_file(*file), content_type_for(*file));
  }
};

StudioServer::StudioServer(StudioOptions options, std::unique_ptr<CommandService> commands)
    : impl_(std::make_unique<Impl>(std::move(options), std::move(commands))) {}

StudioServer::~StudioServer() = default;

int StudioServer::bind() {
  const auto& options = impl_->options;
  if (!is_loopback_host(options.host) && options.token.empty()) {
    throw StudioError("refusing to listen on " + options.host +
                      " without a token: anyone on the network could change the world; pass --token or set "
                      "ERRAND_TOKEN, or listen on 127.0.0.1");
  }
  if (options.port < 0 || options.port > 65535) {
    throw StudioError("port " + std::to_string(options.port) + " is not between 0 and 65535");
  }
  const std::string host = options.host == "localhost" ? "127.0.0.1" : options.host;
  if (options.port == 0) {
    impl_->bound_port = impl_->http.bind_to_any_port(host);
  } else if (impl_->http.bind_to_port(host, options.port)) {
    impl_->bound_port = options.port;
  }
  if (impl_->bound_port <= 0) {
    impl_->bound_port = -1;
    throw StudioError("cannot listen on " + options.host + ":" + std::to_string(options.port) +
                      " (in use, or not an address of this machine)");
  }
  return impl_->bound_port;
}

void StudioServer::run() {
  if (impl_->bound_port < 0) throw StudioError("bind() the studio before run()");
  if (impl_->stopping) return;
  impl_->http.listen_after_bind();
}

void StudioServer::stop() { impl_->stop(); }

int StudioServer::port() const { return impl_->bound_port; }

}  // namespace errand::studio
