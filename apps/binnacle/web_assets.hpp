// The workbench's pages and scripts (apps/binnacle/web/), compiled into the binary by
// cmake/embed_web.cmake so that `binnacle serve` works offline and without an install tree.
#pragma once

#include <string_view>
#include <vector>

namespace binnacle::cli {

struct WebAsset {
    std::string_view name;          ///< the file's name in apps/binnacle/web/, e.g. "app.js"
    std::string_view content_type;  ///< its MIME type
    std::string_view data;          ///< its bytes
};

/// Every embedded file, sorted by name.
const std::vector<WebAsset>& web_assets();

}  // namespace binnacle::cli
