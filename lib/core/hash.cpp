#include "core/hash.h"

#include <openssl/evp.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace csi::core {

std::string Sha256Hex(std::string_view bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr) != 1) {
    throw FailureError("SHA-256 failed inside OpenSSL");
  }
  static const char* kHex = "0123456789abcdef";
  std::string hex;
  hex.reserve(2 * length);
  for (unsigned int i = 0; i < length; ++i) {
    hex += kHex[digest[i] >> 4];
    hex += kHex[digest[i] & 15];
  }
  return hex;
}

std::string Sha256File(const std::string& path) { return Sha256Hex(ReadFile(path)); }

}  // namespace csi::core
