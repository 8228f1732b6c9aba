// binnacle/core/corrector_state.hpp -- the correctors as the adjuster writes them down, and which way to move
// the Flinders bar.
//
// Vocabulary types shared by the ship's physics (ship/correction.hpp), the magnetic latitude
// (sea/latitude.hpp), the compass record (record/record.hpp) and the card (render/), kept here so that none
// of them has to include another's header for a type.
#pragma once

#include <optional>
#include <string>

namespace binnacle {

/// One corrector's state after an adjustment.
struct CorrectorState {
    std::string kind;      ///< "B magnets", "C magnets", "D spheres", "Flinders bar", "heeling magnet", or other
    std::optional<int> count;
    std::string side;      ///< e.g. "red forward", "red starboard", "port", "starboard"
    std::string position;  ///< height, tray, distance, length … as the adjuster writes it
    std::string note;
};

/// Which way to move the Flinders bar (docs/latitude.md §4).
enum class BarSide {
    none,     ///< the induced part is negligible: leave the bar
    forward,  ///< add bar effect forward of the compass (more bar forward, or less bar aft)
    aft,      ///< add bar effect aft of the compass (more bar aft, or less bar forward)
};

}  // namespace binnacle
