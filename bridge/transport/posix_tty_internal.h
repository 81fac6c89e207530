#pragma once

/// @file
/// Helpers of the terminal transports' .cc files (tty_transport, pty_transport,
/// serial_transport): the one form of their error messages and raw mode.

#include <string>

#include "bridge/transport/transport.h"

namespace ddp::bridge::internal {

/// "<what> <path>: <action>: <strerror(errno)>", the one form of every error message here.
std::string ErrnoMessage(const std::string& name, const char* action, int error);

/// Raw mode, 115200 baud 8N1, no flow control, VMIN 1 / VTIME 0 (the descriptor is
/// non-blocking, so reads still return at once).
/// Throws TransportError naming `name`.
void MakeRaw(int fd, const std::string& name);

}  // namespace ddp::bridge::internal
