#include "planner/io/input_file.h"

#include <sys/stat.h>

#include "planner/core/input_error.h"

namespace ddp::planner {

namespace {

// What a non-regular file is, in the words of the message.
const char* KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

}  // namespace

void RequireRegularFile(const std::string& path) {
  struct stat st {};
  // a missing or unreadable file: the open that follows says so in its caller's words
  if (::stat(path.c_str(), &st) != 0) return;
  if (!S_ISREG(st.st_mode)) {
    throw InputError(path + ": not a regular file (" + KindOf(st.st_mode) + ")");
  }
}

}  // namespace ddp::planner
