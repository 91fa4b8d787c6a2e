// bench/hash_check: byte-identity check of the benchmark's frames (`--hash`).
#pragma once

namespace canopy::bench {

// Renders the benchmark scenes (spheres, a clipped close-up, the fill scene)
// at 1 and 2 threads and prints a hash of each G-buffer array and image.
void print_hashes(int width, int height);

} // namespace canopy::bench
