#pragma once
// Helpers shared by the knowledge tests.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "errand/knowledge/knowledge_base.hpp"

namespace errand::knowledge::testing {

inline CategoryId id_of(const KnowledgeBase& kb, std::string_view word) {
  auto id = kb.find(word);
  if (!id) throw std::runtime_error("no category '" + std::string(word) + "'");
  return *id;
}

inline std::vector<std::string> names_of(const KnowledgeBase& kb, const std::vector<CategoryId>& ids) {
  std::vector<std::string> names;
  for (CategoryId id : ids) names.push_back(kb.name(id));
  return names;
}

inline CategorySpec spec(std::string name, std::vector<std::string> parents = {},
                         std::map<std::string, PropertyValue> properties = {}) {
  CategorySpec s;
  s.name = std::move(name);
  s.parents = std::move(parents);
  s.properties = std::move(properties);
  return s;
}

// The error a load throws, so tests can check its file, line and reason.
template <typename Load>
LoadError load_error(Load load) {
  try {
    load();
  } catch (const LoadError& error) {
    return error;
  }
  ADD_FAILURE() << "expected a LoadError";
  return LoadError({}, "no error");
}

}  // namespace errand::knowledge::testing
