// npr/blobs/grow_plane: a G-buffer plane grown in place to a larger frame
// rectangle, for a blob whose fitted outline needs a bigger region and for
// the structure's depth taking in the attached branches. Growing in place
// instead of copying into a second buffer keeps one buffer's memory, not
// two. Private to npr/blobs (not installed).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "raster/rasterizer.hpp"

namespace canopy::npr::blobs {

// One plane of a G-buffer over `from` grown in place to `to` (which holds
// it): each pixel moves to its place in the bigger rows, the new pixels take
// `empty`, as a G-buffer resized to `to` and copied into would hold. The
// rows move last to first, so none is overwritten before it has moved. A
// pixel is `per` elements (4 for an RGBA8 image's bytes).
template <class T>
void grow_plane(std::vector<T>& v, raster::Rect from, raster::Rect to, T empty, size_t per = 1) {
    const size_t W = size_t(from.width) * per, GW = size_t(to.width) * per;
    const size_t dx = size_t(from.x - to.x) * per, dy = size_t(from.y - to.y);
    v.resize(GW * size_t(to.height), empty);
    for (size_t y = size_t(from.height); y-- > 0;) {
        const size_t a = y * W, b = (y + dy) * GW + dx;
        if (a != b)
            std::copy_backward(v.begin() + ptrdiff_t(a), v.begin() + ptrdiff_t(a + W),
                               v.begin() + ptrdiff_t(b + W));
    }
    for (size_t y = 0; y < size_t(to.height); ++y) {
        T* row = v.data() + y * GW;
        if (y < dy || y >= dy + size_t(from.height)) {
            std::fill(row, row + GW, empty);
        } else {
            std::fill(row, row + dx, empty);
            std::fill(row + dx + W, row + GW, empty);
        }
    }
}

} // namespace canopy::npr::blobs
