// antsar::dds::Error: a Cyclone DDS return code as an exception.
#pragma once

#include <dds/dds.h>

#include <stdexcept>
#include <string>

namespace antsar::dds {

// Thrown by every wrapper call that fails. code() is the (negative)
// DDS_RETCODE_* value; what() is "<context>: <dds_strretcode(code)>".
class Error : public std::runtime_error {
 public:
  Error(dds_return_t code, const std::string& context);
  dds_return_t code() const noexcept { return code_; }

 private:
  dds_return_t code_;
};

// Returns rc when rc >= 0 (handles, counts), throws Error when rc < 0.
dds_return_t check(dds_return_t rc, const char* context);

// Human-readable name of a return code (either sign).
std::string retcode_string(dds_return_t rc);

}  // namespace antsar::dds
