#include "ui/emg_source/myo_error_text.h"

#include <QCoreApplication>

namespace acrl::ui {

QString myoErrorText(myo::MyoError error) {
  const auto tr = [](const char* text) { return QCoreApplication::translate("MyoError", text); };
  switch (error) {
    case myo::MyoError::kNone:
      return tr("No error.");
    case myo::MyoError::kNoAdapter:
      return tr("This computer has no Bluetooth adapter.");
    case myo::MyoError::kAdapterOff:
      return tr("Bluetooth is switched off. Switch it on and try again.");
    case myo::MyoError::kAdapterFailed:
      return tr("The Bluetooth adapter could not scan.");
    case myo::MyoError::kPermissionDenied:
      return tr("This program may not use Bluetooth (permission denied).");
    case myo::MyoError::kNoDeviceFound:
      return tr("No Myo armband found. Is it charged and near?");
    case myo::MyoError::kConnectionRefused:
      return tr("The armband refused the connection.");
    case myo::MyoError::kConnectTimeout:
      return tr("Connecting to the armband took too long.");
    case myo::MyoError::kServicesMissing:
      return tr("The device does not offer the Myo's services.");
    case myo::MyoError::kCommandFailed:
      return tr("The armband did not confirm a command.");
    case myo::MyoError::kLinkLost:
      return tr("The link to the armband was lost.");
  }
  return tr("Unknown Bluetooth error.");
}

}  // namespace acrl::ui
