// Set-up and binning of one chunk of a draw's triangles: each triangle's
// tile box (the SIMD decisions for plain triangles, bin_triangle for the
// rest, clipped ones set up here), then the chunk's per-tile lists.
#include <algorithm>

#include "raster/pipeline.hpp"

namespace canopy::raster::detail {

uint32_t tile_box(int x0, int y0, int x1, int y1) {
    const int t = limits::kTileSize;
    return uint32_t(x0 / t) | uint32_t(y0 / t) << 8 | uint32_t(x1 / t) << 16 | uint32_t(y1 / t) << 24;
}

namespace {

// Tile boxes (tile_box's packing) joined: the tiles of either.
uint32_t join_tile_boxes(uint32_t a, uint32_t b) {
    const auto lo = [](uint32_t p, uint32_t q, int shift) {
        return std::min(p >> shift & 255u, q >> shift & 255u) << shift;
    };
    const auto hi = [](uint32_t p, uint32_t q, int shift) {
        return std::max(p >> shift & 255u, q >> shift & 255u) << shift;
    };
    return lo(a, b, 0) | lo(a, b, 8) | hi(a, b, 16) | hi(a, b, 24);
}

// A multisampled draw's binning of triangles ids[0, m), once for all its
// samples: a triangle that sample s would bin directly goes into the list
// once, over the tiles of every sample's box, and is covered there at every
// sample's origin (cover_items_samples); a clipped one gets each sample's
// set-ups, each entry naming its sample. Entries stay in triangle order, so
// each sample's buffer sees its own list's triangles in its order, plus
// some that cover none of its points and write nothing.
void bin_samples(const DrawContext* dcs, int S, const uint32_t* ids, size_t m, bool scalar_reference,
                 Chunk& ch) {
    BinLanes lanes;
    bool keep[BinLanes::kBlock] = {};
    uint32_t range[BinLanes::kBlock];
    size_t done = 0;
    for (int k = 0; k < S && !scalar_reference; ++k) {
        const size_t d = bin_simd(dcs[k], ids, m, lanes);
        if (k > 0 && d != done) { // (a region at the edge of the exact range) all by bin_triangle
            done = 0;
            break;
        }
        done = d;
        for (size_t j = 0; j < done; ++j) {
            if (!lanes.plain[j] || !lanes.keep[j]) continue;
            range[j] = keep[j] ? join_tile_boxes(range[j], lanes.range[j]) : lanes.range[j];
            keep[j] = true;
        }
    }
    // Whether a triangle is plain (all outcodes 0) does not depend on the
    // origin: the last sample's lanes say it for all.
    for (size_t j = 0; j < m; ++j) {
        const uint32_t tri = ids[j];
        if (j < done && lanes.plain[j]) {
            if (keep[j]) {
                ch.entry.push_back(tri);
                ch.range.push_back(range[j]);
            }
            continue;
        }
        bool direct = false;
        uint32_t box = 0;
        for (int k = 0; k < S; ++k) {
            Bin b = bin_triangle(dcs[k], tri, ch.clipped);
            if (b.direct) {
                const uint32_t r = tile_box(b.x0, b.y0, b.x1, b.y1);
                box = direct ? join_tile_boxes(box, r) : r;
                direct = true;
            }
            for (uint32_t i = b.first_clipped; i < b.first_clipped + b.clipped_count; ++i) {
                const TriSetup& s = ch.clipped[i];
                ch.entry.push_back(kClippedEntry | uint32_t(k) << kClippedSampleShift | i);
                ch.range.push_back(tile_box(s.x0, s.y0, s.x1, s.y1));
            }
        }
        // Direct or clipped is the outcodes' choice, the same for every sample.
        if (direct) {
            ch.entry.push_back(tri);
            ch.range.push_back(box);
        }
    }
}

} // namespace

void bin_chunk(const DrawContext* dcs, int S, uint64_t begin, uint64_t end, int tiles_x, uint32_t ntiles,
               Chunk& ch) {
    const DrawContext& dc = dcs[0];
    const DrawOptions& opt = dc.opt;
    ch.clipped.clear();
    ch.entry.clear();
    ch.range.clear();
    BinLanes lanes;
    uint32_t ids[BinLanes::kBlock];
    for (uint64_t block = begin; block < end; block += BinLanes::kBlock) {
        const size_t m = size_t(std::min<uint64_t>(BinLanes::kBlock, end - block));
        for (size_t j = 0; j < m; ++j)
            ids[j] = opt.triangles.empty() ? uint32_t(block + j) : opt.triangles[block + j];
        if (S > 1) {
            bin_samples(dcs, S, ids, m, opt.scalar_reference, ch);
            continue;
        }
        // The reference decides alone for the scalar reference and the tail.
        const size_t done = opt.scalar_reference ? 0 : bin_simd(dc, ids, m, lanes);
        for (size_t j = 0; j < m; ++j) {
            const uint32_t tri = ids[j];
            if (j < done && lanes.plain[j]) {
                if (lanes.keep[j]) {
                    ch.entry.push_back(tri);
                    ch.range.push_back(lanes.range[j]);
                }
                continue;
            }
            Bin b = bin_triangle(dc, tri, ch.clipped);
            if (b.direct) {
                ch.entry.push_back(tri);
                ch.range.push_back(tile_box(b.x0, b.y0, b.x1, b.y1));
            }
            for (uint32_t k = b.first_clipped; k < b.first_clipped + b.clipped_count; ++k) {
                const TriSetup& s = ch.clipped[k];
                ch.entry.push_back(kClippedEntry | k);
                ch.range.push_back(tile_box(s.x0, s.y0, s.x1, s.y1));
            }
        }
    }
    // Most triangles touch one tile: its index straight away.
    const auto one_tile = [&](uint32_t r) {
        return (r & 0xFFFFu) == (r >> 16) ? (r >> 8 & 255) * uint32_t(tiles_x) + (r & 255) : ~0u;
    };
    ch.offset.assign(ntiles + 1, 0);
    for (uint32_t r : ch.range) {
        if (const uint32_t t = one_tile(r); t != ~0u) {
            ++ch.offset[t + 1];
            continue;
        }
        for (uint32_t ty = (r >> 8) & 255; ty <= r >> 24; ++ty)
            for (uint32_t tx = r & 255; tx <= ((r >> 16) & 255); ++tx)
                ++ch.offset[ty * uint32_t(tiles_x) + tx + 1];
    }
    for (uint32_t t = 0; t < ntiles; ++t) ch.offset[t + 1] += ch.offset[t];
    ch.items.resize(ch.offset[ntiles]);
    ch.fill.assign(ch.offset.begin(), ch.offset.end() - 1);
    for (size_t k = 0; k < ch.range.size(); ++k) {
        const uint32_t r = ch.range[k];
        if (const uint32_t t = one_tile(r); t != ~0u) {
            ch.items[ch.fill[t]++] = ch.entry[k];
            continue;
        }
        for (uint32_t ty = (r >> 8) & 255; ty <= r >> 24; ++ty)
            for (uint32_t tx = r & 255; tx <= ((r >> 16) & 255); ++tx)
                ch.items[ch.fill[ty * uint32_t(tiles_x) + tx]++] = ch.entry[k];
    }
}

} // namespace canopy::raster::detail
