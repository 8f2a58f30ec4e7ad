#pragma once
// The JSON form of a world's semantic layers that the studio's API speaks (docs/api.md): what
// GET /api/world returns and PUT /api/world accepts. Decoding is strict, because the body comes
// from a browser or a script: a missing id, a wrong type or an unknown field is a JsonShapeError
// naming the exact place ("rooms[2].outline[1].x: expected a number"), never a crash.

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "errand/common/error.hpp"
#include "errand/world/entities.hpp"

namespace errand::studio {

// A JSON body that does not have the documented shape. `path` is where, in JSONPath-like
// notation without the leading "$." ("rooms[2].outline"); empty for the whole body.
class JsonShapeError : public std::runtime_error {
 public:
  JsonShapeError(std::string path, std::string reason);

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& reason() const { return reason_; }

 private:
  std::string path_;
  std::string reason_;
};

// {"name", "rooms", "doors", "locations", "objects", "people", "unplaced"}.
[[nodiscard]] nlohmann::json to_json(const world::SemanticMap& map);
// The inverse of to_json: semantic_map_from_json(to_json(m)) == m. `ignored_keys` are top-level
// keys that may be present and are skipped (e.g. "revision" of a PUT body).
[[nodiscard]] world::SemanticMap semantic_map_from_json(const nlohmann::json& body,
                                                        const std::vector<std::string>& ignored_keys = {});

// A list of corners [{"x": 1, "y": 2}, ...] as every outline and footprint is written; reading
// one says where it is wrong with `path` as the list's place ("a[1].y: expected a number").
[[nodiscard]] nlohmann::json to_json(const std::vector<world::Point2>& points);
[[nodiscard]] std::vector<world::Point2> points_from_json(const nlohmann::json& list, const std::string& path);
[[nodiscard]] world::Point2 point_from_json(const nlohmann::json& point, const std::string& path);

// [{"severity": "error", "entity": "kitchen", "code": "room_overlap", "message": "..."}].
[[nodiscard]] nlohmann::json to_json(const std::vector<Diagnostic>& diagnostics);

}  // namespace errand::studio
