#include "launcher/dds/error.h"

namespace antsar::dds {

std::string retcode_string(dds_return_t rc) {
  const char* s = dds_strretcode(rc < 0 ? -rc : rc);
  return s ? std::string(s) : std::string("unknown return code ") + std::to_string(rc);
}

Error::Error(dds_return_t code, const std::string& context)
    : std::runtime_error(context + ": " + retcode_string(code)), code_(code) {}

dds_return_t check(dds_return_t rc, const char* context) {
  if (rc < 0) throw Error(rc, context);
  return rc;
}

}  // namespace antsar::dds
