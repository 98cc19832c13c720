#include "core/store/consent_form.h"

#include <QCryptographicHash>
#include <QFile>
#include <sstream>
#include <stdexcept>

namespace acrl::store {

ConsentForm ConsentForm::parse(const std::string& text, const std::string& source) {
  ConsentForm form;
  form.source = source;
  form.text = text;
  std::istringstream lines(text);
  std::string line;
  bool first = true;
  while (std::getline(lines, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (first) {
      first = false;
      const std::string prefix = "<!-- consent-form version:";
      const auto end = line.rfind("-->");
      if (line.compare(0, prefix.size(), prefix) != 0 || end == std::string::npos)
        throw std::invalid_argument(source +
                                    ": the first line must be <!-- consent-form version: X -->");
      std::string version = line.substr(prefix.size(), end - prefix.size());
      version.erase(0, version.find_first_not_of(' '));
      version.erase(version.find_last_not_of(' ') + 1);
      if (version.empty()) throw std::invalid_argument(source + ": the version is empty");
      form.version = version;
      continue;
    }
    const std::string box = "- [ ] ";
    if (line.compare(0, box.size(), box) == 0) form.items.push_back(line.substr(box.size()));
  }
  if (form.version.empty()) throw std::invalid_argument(source + ": empty consent form");
  if (form.items.empty())
    throw std::invalid_argument(source + ": no items to agree to (lines \"- [ ] ...\")");
  form.sha256 =
      QCryptographicHash::hash(QByteArray::fromStdString(text), QCryptographicHash::Sha256)
          .toHex()
          .toStdString();
  return form;
}

ConsentForm ConsentForm::load(const std::string& source) {
  QFile file(QString::fromStdString(source));
  if (!file.open(QIODevice::ReadOnly))
    throw std::invalid_argument(
        source + ": cannot read the consent form: " + file.errorString().toStdString());
  return parse(file.readAll().toStdString(), source);
}

std::string defaultConsentFormSource(const std::string& language) {
  if (language == "fr" || language == "de") return ":/consent/consent_form_" + language + ".md";
  return ":/consent/consent_form_en.md";
}

}  // namespace acrl::store
