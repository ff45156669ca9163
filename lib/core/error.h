// Typed errors that carry the process exit code, the compared values and a hint.
#pragma once

#include <stdexcept>
#include <string>

namespace csi::core {

// Fixed, documented exit codes (docs/errors.md, "Exit codes"). Never renumber.
enum class ExitCode : int {
  kOk = 0,
  kFailure = 1,       // anything not covered below
  kUsage = 2,         // bad command line or option values
  kInputMissing = 3,  // an input file is missing or unreadable
  kBadFormat = 4,     // malformed, corrupt or too-new file
  kNumerical = 5,     // a solver diverged, NaN, singular system
  kInterrupted = 130  // SIGINT
};

// Base of every error the library throws. `what()` is the one-line message,
// `hint()` an optional suggestion printed on the following line.
class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message, std::string hint = "")
      : std::runtime_error(message), code_(code), hint_(std::move(hint)) {}
  ExitCode code() const { return code_; }
  const std::string& hint() const { return hint_; }

 private:
  ExitCode code_;
  std::string hint_;
};

#define CSI_DEFINE_ERROR(Name, Code)                                     \
  class Name : public Error {                                            \
   public:                                                               \
    explicit Name(const std::string& message, std::string hint = "")     \
        : Error(Code, message, std::move(hint)) {}                       \
  };

CSI_DEFINE_ERROR(FailureError, ExitCode::kFailure)
CSI_DEFINE_ERROR(UsageError, ExitCode::kUsage)
CSI_DEFINE_ERROR(InputError, ExitCode::kInputMissing)
CSI_DEFINE_ERROR(FormatError, ExitCode::kBadFormat)
CSI_DEFINE_ERROR(NumericalError, ExitCode::kNumerical)
CSI_DEFINE_ERROR(InterruptedError, ExitCode::kInterrupted)

#undef CSI_DEFINE_ERROR

}  // namespace csi::core
