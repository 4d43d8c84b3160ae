// `corca keys DIR` (issue 24 item 5, docs/security.md): DDS-Security's files for a fleet. One
// certificate authority (identity and permissions CA both), and for each process of the fleet
// (the coordinator, the sim host, each agent block as `corca launch` splits it) a folder with the
// CA's certificate, its own certificate and private key, and the governance and its permissions
// signed by the CA as S/MIME, as Fast DDS's builtin plugins read them. Keys are ECDSA P-256.
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/rand.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>
#include <sys/stat.h>

#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "dds/security_names.h"
#include "tools/corca/command.h"

namespace corca::cli {
namespace {

namespace fs = std::filesystem;
namespace sec = dds::security;

// Domains every corca process may use (bus flags: 0-232).
constexpr int kDomainMin = 0;
constexpr int kDomainMax = 232;

struct KeysFlags {
  std::string dir;
  int agents = 0;
  int agentsPerProcess = 1;
  int days = 365;
  bool force = false;
};

using Key = std::unique_ptr<EVP_PKEY, decltype(&EVP_PKEY_free)>;
using Cert = std::unique_ptr<X509, decltype(&X509_free)>;
using Bio = std::unique_ptr<BIO, decltype(&BIO_free_all)>;

// OpenSSL's reason for the last failure, for the one line the user sees.
[[noreturn]] void opensslFailed(const std::string& what) {
  const unsigned long code = ERR_get_error();
  char reason[256] = "unknown reason";
  if (code != 0) ERR_error_string_n(code, reason, sizeof reason);
  throw std::runtime_error("corca keys: " + what + ": " + reason);
}

Key newKey() {
  Key key(EVP_EC_gen("P-256"), &EVP_PKEY_free);
  if (!key) opensslFailed("cannot make an EC P-256 key");
  return key;
}

void addExtension(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
  if (!ext || !X509_add_ext(cert, ext, -1)) {
    X509_EXTENSION_free(ext);
    opensslFailed(std::string("cannot add the extension ") + value);
  }
  X509_EXTENSION_free(ext);
}

// A certificate for `subject`'s key, signed by `issuerKey` (itself for the CA).
Cert newCertificate(X509_NAME* subject, EVP_PKEY* key, X509* issuer, EVP_PKEY* issuerKey, bool ca,
                    int days) {
  Cert cert(X509_new(), &X509_free);
  if (!cert) opensslFailed("cannot make a certificate");
  unsigned char serial[16];
  if (RAND_bytes(serial, sizeof serial) != 1) opensslFailed("no random serial");
  serial[0] &= 0x7f;  // positive
  BIGNUM* bn = BN_bin2bn(serial, sizeof serial, nullptr);
  const bool ok = bn && BN_to_ASN1_INTEGER(bn, X509_get_serialNumber(cert.get()));
  BN_free(bn);
  if (!ok || !X509_set_version(cert.get(), 2) ||
      !X509_gmtime_adj(X509_getm_notBefore(cert.get()), -3600) ||
      !X509_gmtime_adj(X509_getm_notAfter(cert.get()), 86400L * days) ||
      !X509_set_subject_name(cert.get(), subject) ||
      !X509_set_issuer_name(cert.get(), issuer ? X509_get_subject_name(issuer) : subject) ||
      !X509_set_pubkey(cert.get(), key))
    opensslFailed("cannot fill a certificate");
  X509* signer = issuer ? issuer : cert.get();
  if (ca) {
    addExtension(cert.get(), signer, NID_basic_constraints, "critical,CA:TRUE");
    addExtension(cert.get(), signer, NID_key_usage, "critical,keyCertSign,cRLSign,digitalSignature");
  } else {
    addExtension(cert.get(), signer, NID_basic_constraints, "critical,CA:FALSE");
    addExtension(cert.get(), signer, NID_key_usage, "critical,digitalSignature,keyAgreement");
  }
  addExtension(cert.get(), signer, NID_subject_key_identifier, "hash");
  if (!X509_sign(cert.get(), issuerKey, EVP_sha256())) opensslFailed("cannot sign a certificate");
  return cert;
}

Bio openFile(const fs::path& path, bool secret) {
  Bio out(BIO_new_file(path.c_str(), "w"), &BIO_free_all);
  if (!out) throw std::runtime_error("corca keys: " + path.string() + ": cannot write file");
  if (secret) fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write);
  return out;
}

void closeFile(Bio& out, const fs::path& path) {
  if (BIO_flush(out.get()) != 1)
    throw std::runtime_error("corca keys: " + path.string() + ": cannot write file");
}

void writeCertificate(const fs::path& path, X509* cert) {
  Bio out = openFile(path, false);
  if (!PEM_write_bio_X509(out.get(), cert)) opensslFailed("cannot write " + path.string());
  closeFile(out, path);
}

void writeKey(const fs::path& path, EVP_PKEY* key) {
  Bio out = openFile(path, true);
  if (!PEM_write_bio_PrivateKey(out.get(), key, nullptr, nullptr, 0, nullptr, nullptr))
    opensslFailed("cannot write " + path.string());
  closeFile(out, path);
}

// `text` signed by the CA as S/MIME (clear text with a detached signature), as
// `openssl smime -sign -text` writes it and Fast DDS's Access-Permissions reads it.
void writeSigned(const fs::path& path, const std::string& text, X509* ca, EVP_PKEY* caKey) {
  const int flags = PKCS7_TEXT | PKCS7_DETACHED | PKCS7_STREAM;
  Bio in(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())), &BIO_free_all);
  if (!in) opensslFailed("cannot buffer " + path.string());
  std::unique_ptr<PKCS7, decltype(&PKCS7_free)> p7(PKCS7_sign(ca, caKey, nullptr, in.get(), flags),
                                                   &PKCS7_free);
  if (!p7) opensslFailed("cannot sign " + path.string());
  Bio out = openFile(path, false);
  if (!SMIME_write_PKCS7(out.get(), p7.get(), in.get(), flags))
    opensslFailed("cannot write " + path.string());
  closeFile(out, path);
}

std::string utcText(std::time_t t) {
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &tm);
  return text;
}

// The folders a previous `corca keys` made in `dir`, removed by --force (nothing else is).
void removeOldKeys(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory() && (name == "ca" || name == "simhost" || name == "coordinator" ||
                                 name.rfind("agent-", 0) == 0))
      fs::remove_all(entry.path());
  }
}

int makeKeys(const KeysFlags& flags) {
  const fs::path dir = flags.dir;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw flags::UsageError(flags.dir + ": exists and is not a folder");
  if (fs::is_directory(dir, ec) && !fs::is_empty(dir, ec)) {
    if (!flags.force)
      throw flags::UsageError(flags.dir + ": folder is not empty (--force to replace its keys)");
    removeOldKeys(dir);
  }
  fs::create_directories(dir / "ca", ec);
  if (ec) throw std::runtime_error("corca keys: " + flags.dir + ": " + ec.message());

  const Key caKey = newKey();
  std::unique_ptr<X509_NAME, decltype(&X509_NAME_free)> caName(sec::newSubjectName("corca-ca"),
                                                               &X509_NAME_free);
  const Cert ca = newCertificate(caName.get(), caKey.get(), nullptr, caKey.get(), true, flags.days);
  writeCertificate(dir / "ca" / sec::kCaFile, ca.get());
  writeKey(dir / "ca" / "ca.key", caKey.get());

  const std::time_t now = std::time(nullptr);
  const std::string notBefore = utcText(now - 3600);
  const std::string notAfter = utcText(now + 86400L * flags.days);
  const std::string governance = sec::governanceXml(kDomainMin, kDomainMax);
  for (const sec::Identity& who : sec::fleetIdentities(flags.agents, flags.agentsPerProcess)) {
    const fs::path folder = dir / who.folder();
    fs::create_directories(folder, ec);
    if (ec) throw std::runtime_error("corca keys: " + folder.string() + ": " + ec.message());
    const Key key = newKey();
    std::unique_ptr<X509_NAME, decltype(&X509_NAME_free)> name(
        sec::newSubjectName(who.commonName()), &X509_NAME_free);
    const Cert cert =
        newCertificate(name.get(), key.get(), ca.get(), caKey.get(), false, flags.days);
    writeCertificate(folder / sec::kCaFile, ca.get());
    writeCertificate(folder / sec::kCertFile, cert.get());
    writeKey(folder / sec::kKeyFile, key.get());
    writeSigned(folder / sec::kGovernanceFile, governance, ca.get(), caKey.get());
    writeSigned(folder / sec::kPermissionsFile,
                sec::permissionsXml(who, kDomainMin, kDomainMax, notBefore, notAfter), ca.get(),
                caKey.get());
  }
  const int blocks = (flags.agents + flags.agentsPerProcess - 1) / flags.agentsPerProcess;
  std::cout << "corca keys: " << flags.dir << ": a CA and " << blocks + 2
            << " process folders (coordinator, simhost, " << blocks << " agent blocks), valid "
            << flags.days << " days; keep " << (dir / "ca" / "ca.key").string() << " offline\n";
  return kExitOk;
}

}  // namespace

Command addKeysCommand(CLI::App& parent) {
  auto flags = std::make_shared<KeysFlags>();
  Command c;
  c.app = parent.add_subcommand(
      "keys",
      "Make DDS-Security's CA, certificates and signed permissions for a fleet "
      "(docs/security.md)");
  c.app->add_option("DIR", flags->dir, "Folder to make (one subfolder per process)")->required();
  c.app->add_option("--agents", flags->agents, "Agents in the fleet")
      ->required()
      ->check(flags::kPositiveInteger);
  c.app
      ->add_option("--agents-per-process", flags->agentsPerProcess,
                   "Agents per agent process, as given to corca launch (1: one per robot)")
      ->check(flags::kPositiveInteger);
  c.app->add_option("--days", flags->days, "Days the certificates and permissions stay valid")
      ->check(CLI::Range(1, 36500));
  c.app->add_flag("--force", flags->force, "Replace the keys in a folder that holds some");
  c.run = [flags] { return makeKeys(*flags); };
  return c;
}

}  // namespace corca::cli
