#pragma once
// English inflection of category words, used where a category declares no plural of its own.

#include <string>
#include <string_view>

namespace errand::knowledge {

// The plural of a singular noun phrase: the last word is inflected ("trash bin" -> "trash bins",
// "shelf" -> "shelves", "box" -> "boxes", "berry" -> "berries", "person" -> "people").
[[nodiscard]] std::string plural_of(std::string_view singular);

}  // namespace errand::knowledge
