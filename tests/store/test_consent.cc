// The consent forms and the consent store: the form's version, items and hash; the store's
// gate (confirmed, same version, not withdrawn); and its separation from the study database.
#include <gtest/gtest.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QCryptographicHash>
#include <filesystem>

#include "core/store/consent_form.h"
#include "core/store/consent_store.h"
#include "core/store/study_database.h"

namespace acrl::store {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const char* name) {
  const fs::path dir =
      fs::temp_directory_path() / ("acrl-consent-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

const char* kForm =
    "<!-- consent-form version: 2.1 -->\n"
    "# Consent\n"
    "Some text.\n"
    "- [ ] First item.\n"
    "- a plain bullet, not an item\n"
    "- [ ] Second item.\n";

TEST(ConsentForm, ReadsVersionItemsAndHash) {
  const ConsentForm form = ConsentForm::parse(kForm, "test");
  EXPECT_EQ(form.version, "2.1");
  EXPECT_EQ(form.items, (std::vector<std::string>{"First item.", "Second item."}));
  // SHA-256 of the exact text, computed independently of the parser
  EXPECT_EQ(form.sha256, QCryptographicHash::hash(QByteArray(kForm), QCryptographicHash::Sha256)
                             .toHex()
                             .toStdString());
  EXPECT_NE(ConsentForm::parse(std::string(kForm) + " ", "test").sha256, form.sha256);
}

TEST(ConsentForm, RefusesAFormWithoutVersionOrItems) {
  EXPECT_THROW(ConsentForm::parse("# Consent\n- [ ] item\n", "no-version.md"),
               std::invalid_argument);
  EXPECT_THROW(ConsentForm::parse("<!-- consent-form version: 1 -->\nno items\n", "no-items.md"),
               std::invalid_argument);
  EXPECT_THROW(ConsentForm::load("/nonexistent/form.md"), std::invalid_argument);
}

TEST(ConsentForm, TheBuiltInFormsShareOneVersionAndTheirItems) {
  const ConsentForm en = ConsentForm::load(defaultConsentFormSource("en"));
  const ConsentForm fr = ConsentForm::load(defaultConsentFormSource("fr"));
  const ConsentForm de = ConsentForm::load(defaultConsentFormSource("de"));
  EXPECT_EQ(en.version, "1.0");
  EXPECT_EQ(fr.version, en.version);
  EXPECT_EQ(de.version, en.version);
  EXPECT_EQ(en.items.size(), 4u);
  EXPECT_EQ(fr.items.size(), en.items.size());
  EXPECT_EQ(de.items.size(), en.items.size());
  EXPECT_EQ(defaultConsentFormSource("xx"), defaultConsentFormSource("en"));
}

ConsentRecord consentOf(const std::string& code, const std::string& name) {
  ConsentRecord c;
  c.participantCode = code;
  c.fullName = name;
  c.formVersion = "1.0";
  c.formSha256 = "abc";
  c.itemsAgreed = {"First item.", "Second item."};
  c.experimenterConfirmed = true;
  return c;
}

TEST(ConsentStore, NoValidConsentWithoutARecordOfTheCurrentVersion) {
  const fs::path dir = tempDir("gate");
  ConsentStore store((dir / "consent.sqlite").string());
  EXPECT_FALSE(store.validConsent("P-7KXR", "1.0"));
  store.record(consentOf("P-7KXR", "Ada Lovelace"));
  const auto valid = store.validConsent("P-7KXR", "1.0");
  ASSERT_TRUE(valid);
  EXPECT_EQ(valid->fullName, "Ada Lovelace");
  EXPECT_EQ(valid->itemsAgreed.size(), 2u);
  EXPECT_FALSE(valid->signedUtc.empty());
  EXPECT_FALSE(store.validConsent("P-7KXR", "2.0"));  // a new form version needs a new consent
  EXPECT_FALSE(store.validConsent("P-3CDF", "1.0"));
}

TEST(ConsentStore, RefusesAnIncompleteConsent) {
  const fs::path dir = tempDir("incomplete");
  ConsentStore store((dir / "consent.sqlite").string());
  ConsentRecord noName = consentOf("P-7KXR", "  ");
  EXPECT_THROW(store.record(noName), StoreError);
  ConsentRecord unconfirmed = consentOf("P-7KXR", "Ada");
  unconfirmed.experimenterConfirmed = false;
  EXPECT_THROW(store.record(unconfirmed), StoreError);
  ConsentRecord nothingAgreed = consentOf("P-7KXR", "Ada");
  nothingAgreed.itemsAgreed.clear();
  EXPECT_THROW(store.record(nothingAgreed), StoreError);
  EXPECT_TRUE(store.records().empty());
}

TEST(ConsentStore, WithdrawalKeepsTheRecordWithItsDate) {
  const fs::path dir = tempDir("withdraw");
  ConsentStore store((dir / "consent.sqlite").string());
  store.record(consentOf("P-7KXR", "Ada Lovelace"));
  EXPECT_EQ(store.markWithdrawn("P-7KXR"), 1);
  EXPECT_FALSE(store.validConsent("P-7KXR", "1.0"));
  const auto all = store.records();
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].fullName, "Ada Lovelace");
  EXPECT_FALSE(all[0].withdrawnUtc.empty());
}

TEST(ConsentStore, RefusesToShareTheStudyDatabasesFile) {
  const fs::path dir = tempDir("separate");
  const std::string study = (dir / "study.sqlite").string();
  { StudyDatabase db(study); }
  EXPECT_THROW(ConsentStore store(study), StoreError);
}

}  // namespace
}  // namespace acrl::store

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);  // the built-in forms are Qt resources
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
