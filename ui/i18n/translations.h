#pragma once

#include <QString>

namespace acrl {
namespace ui {

/// Installs the application's translation for `language` ("fr" or "de"; English is the source
/// language and needs none), and Qt's own where the system has it. Returns false when no
/// translation for `language` is built in.
bool installTranslations(const QString& language);

}  // namespace ui
}  // namespace acrl
