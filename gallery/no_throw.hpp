// gallery/no_throw: the figure makers' guard, private to gallery/ (not
// installed): runs a maker and turns anything thrown out of it (by the
// drawing code or by the sink) into an Error, so no exception leaves the
// module (as scene/render.cpp does).
#pragma once

#include <exception>
#include <new>
#include <string>

#include "core/status.hpp"

namespace canopy::gallery::detail {

template <class F>
Status no_throw(const char* what, F&& make) {
    try {
        return make();
    } catch (const std::bad_alloc&) {
        return make_error(ErrorKind::LimitExceeded, std::string("out of memory while drawing ") + what);
    } catch (const std::exception& e) {
        return make_error(ErrorKind::Internal,
                          std::string("unexpected failure while drawing ") + what + ": " + e.what());
    }
}

} // namespace canopy::gallery::detail
