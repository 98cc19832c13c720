#pragma once

#include <string>
#include <vector>

namespace acrl::store {

/// A consent form: Markdown, read from a resource template or a study's own file. Its first
/// line names its version, `<!-- consent-form version: 1.0 -->`; every line of the form
/// `- [ ] text` is an item the participant must tick. The SHA-256 of the exact text is kept with
/// each consent, so a record says precisely what was agreed to.
struct ConsentForm {
  std::string source;              ///< where it was read from (a resource path or a file)
  std::string text;                ///< the Markdown as shown
  std::string version;             ///< from the first line
  std::string sha256;              ///< hex digest of `text`
  std::vector<std::string> items;  ///< the required items, in order

  /// Parses a form. Throws std::invalid_argument naming `source` for a missing version line or
  /// a form without items.
  static ConsentForm parse(const std::string& text, const std::string& source);
  /// Reads a form from a Qt resource (":/consent/...") or a file. Throws std::invalid_argument
  /// (unreadable or malformed, naming the source).
  static ConsentForm load(const std::string& source);
};

/// The built-in form for `language` ("en", "fr", "de"; English otherwise).
std::string defaultConsentFormSource(const std::string& language);

}  // namespace acrl::store
