// binnacle/nmea/heading_output.hpp -- the corrected heading going back out to the bridge: NMEA 0183 HDG with
// its deviation and variation fields filled from the current table, HDT, and Signal K delta messages
// (docs/nmea.md, "Output").
//
//   $HCHDG,x.x,y.y,a,z.z,b*hh<CR><LF>   compass (magnetic sensor) heading, deviation E/W, variation E/W
//   $HCHDT,x.x,T*hh<CR><LF>             true heading = compass + deviation + variation
// The framing and the checksum are sentence_writer.hpp's (with_checksum). Angles are written with one
// decimal (the sensors' resolution), headings in [0, 360) — except the heading of an HDG sent back for
// one received (format_hdg with the received Hdg), which keeps the received field's characters exactly
// ("123.456" stays "123.456", "360.0" stays "360.0"): the heading passed on is the one read.
//
// Signal K (signalk.org, specification 1.7, "Delta format"): one JSON object
//   {"context":"vessels.self","updates":[{"source":{"label":"binnacle","type":"NMEA0183","talker":"HC",
//     "sentence":"HDG"},"timestamp":"…Z",
//     "values":[{"path":"navigation.headingMagnetic","value":…}, …]}]}
// with every angle in radians (Signal K's unit), east positive, headings in [0, 2π).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "binnacle/nmea/sentence_writer.hpp"  // with_checksum, for the callers that wrote sentences through here

namespace binnacle::nmea {

/// HDG from the compass heading (degrees, any value: reduced to [0, 360)) and, when known, the deviation
/// and the variation (degrees, east positive); an absent value leaves its two fields null. `talker` is
/// two characters ("HC" magnetic compass). Throws InputError for a non-finite angle or a talker that is
/// not two upper-case letters or digits.
std::string format_hdg(std::string_view talker, double compass_heading_deg, std::optional<double> deviation_deg,
                       std::optional<double> variation_deg);

/// HDG sent back for the HDG `received`: its heading field as received (received.heading_text: the same
/// characters, not rounded nor reduced), with the deviation and variation given (as above, 0.1°). When the
/// text was not kept (a field longer than FieldText::capacity, only possible with padding) the heading is
/// written as the shortest text that reads back as the same number. Throws InputError when the HDG has
/// no heading, the kept text is not a number, or as above.
std::string format_hdg(std::string_view talker, const Hdg& received, std::optional<double> deviation_deg,
                       std::optional<double> variation_deg);

/// HDT from the true heading (degrees, reduced to [0, 360)).
std::string format_hdt(std::string_view talker, double true_heading_deg);

/// One Signal K delta with whatever is known (degrees in, radians out). `timestamp_iso` is the UTC time
/// in ISO 8601 ("2026-06-01T12:00:00.100Z"); empty leaves the timestamp out (the server stamps it).
/// Returns the JSON text, one line, without a newline.
struct SignalKHeading {
    std::optional<double> heading_magnetic_deg;    ///< navigation.headingMagnetic (compass + deviation)
    std::optional<double> heading_true_deg;        ///< navigation.headingTrue
    std::optional<double> magnetic_deviation_deg;  ///< navigation.magneticDeviation
    std::optional<double> magnetic_variation_deg;  ///< navigation.magneticVariation
};
/// The update's `source`, with the fields the Signal K specification asks of one (schemas/definitions.json,
/// "source": `label` and `type` required; for NMEA 0183 also `talker` and `sentence`, as in its "Direct
/// Inclusion Method" example). A server names the source label.talker ("binnacle.HC"); without a talker
/// signalk-server shows it as "binnacle.XX". The values are what binnacle sends as its HDG: talker is the
/// output talker (binnacle nmea --output-talker), sentence "HDG".
struct SignalKSource {
    std::string label = "binnacle";
    std::string type = "NMEA0183";
    std::string talker = "HC";    ///< two upper-case letters or digits (checked like format_hdg's)
    std::string sentence = "HDG";
};
std::string signalk_delta(const SignalKHeading& values, std::string_view timestamp_iso,
                          const SignalKSource& source = {});

/// The ISO 8601 UTC text of a Unix time, with milliseconds: 1780315200.1 → "2026-06-01T12:00:00.100Z".
std::string iso8601_utc(double unix_seconds);

}  // namespace binnacle::nmea
