// Tools that measure something write it into models/MODEL_CARD.md themselves, each into its
// own block after the marker that train_classifier.py keeps, so no number there is typed
// by hand and rerunning one tool leaves the other's block alone.
#pragma once

#include <string>

namespace ekf_dqn_safety {

// Must match model_card.KEPT_SECTIONS_MARKER (src/ekf_dqn_safety_training/model_card.py).
inline const char* const kKeptSectionsMarker =
    "<!-- sections below are not written by train_classifier.py -->";

// Replaces the block between "<!-- begin TAG -->" and "<!-- end TAG -->" in the card, or
// appends one (after the marker, added if missing). Throws std::runtime_error naming the
// file when it cannot be read or written.
void writeCardSection(const std::string& card_path, const std::string& tag,
                      const std::string& markdown);

// printf onto the end of a string (the tools build their Markdown with it).
void appendf(std::string& out, const char* fmt, ...) __attribute__((format(printf, 2, 3)));

}  // namespace ekf_dqn_safety
