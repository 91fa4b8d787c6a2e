// cli/exit_codes: what `canopy` returns, documented in docs/cli.md.
#pragma once

#include "core/status.hpp"

namespace canopy::cli {

enum ExitCode : int {
    kExitOk = 0,
    kExitDifferent = 1,    // `canopy diff`: the images differ; `check-manifests`: frames missing
    kExitUsage = 2,        // bad command line
    kExitInvalidInput = 3, // an input file or value is malformed
    kExitLimit = 4,        // an input passes a documented limit
    kExitIo = 5,           // a file could not be read or written
    kExitUnsupported = 6,  // well-formed but not something Canopy reads
    kExitInternal = 70,    // a bug in Canopy
    kExitCancelled = 130,  // the work was stopped before its end (as a shell reports Ctrl-C)
};

inline int exit_code_for(const Error& e) {
    switch (e.kind) {
    case ErrorKind::InvalidInput:
        return kExitInvalidInput;
    case ErrorKind::LimitExceeded:
        return kExitLimit;
    case ErrorKind::Unsupported:
        return kExitUnsupported;
    case ErrorKind::Io:
        return kExitIo;
    case ErrorKind::Internal:
        return kExitInternal;
    case ErrorKind::Cancelled:
        return kExitCancelled;
    }
    return kExitInternal;
}

// Prints "canopy: <error>" on stderr and returns its exit code.
int report(const Error& e);

} // namespace canopy::cli
