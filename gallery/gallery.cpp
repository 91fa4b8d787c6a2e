// gallery::all_figures (gallery/gallery.hpp): the three figure makers in page order.
#include "gallery/gallery.hpp"

#include "gallery/blob_figures.hpp"
#include "gallery/movies.hpp"
#include "gallery/region_figures.hpp"

namespace canopy::gallery {

Status all_figures(raster::ThreadPool& pool, const FigureSink& sink) {
    if (Status s = blob_figures(pool, sink); !s) return s;
    if (Status s = blob_movies(pool, sink); !s) return s;
    return region_figures(pool, sink);
}

} // namespace canopy::gallery
