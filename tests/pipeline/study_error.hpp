#pragma once
// The InputError message that parsing a study text gives, for the study tests' checks of messages.
#include <string>

#include "slosh/common/error.hpp"
#include "slosh/pipeline/study.hpp"

namespace slosh::test {

/// What parse_study_text(text, "s.toml", o) throws, or "(no error)".
inline std::string study_error(const std::string& text, const pipeline::StudyOptions& o = {}) {
  try {
    pipeline::parse_study_text(text, "s.toml", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace slosh::test
