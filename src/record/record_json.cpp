// Export and import of the compass record as JSON (docs/record.md §Export).
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "binnacle/core/error.hpp"
#include "binnacle/core/json_input.hpp"
#include "binnacle/core/text.hpp"
#include "binnacle/record/record.hpp"
#include "binnacle/version.hpp"

namespace binnacle {

namespace {
using json = nlohmann::ordered_json;

constexpr const char* format_name = "binnacle-record";
constexpr int format_version = 1;

json opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

/// The first string of `j` (depth first, in key order) that is not UTF-8, as its path ("vessels[0].name")
/// and the offending byte's escape and offset; nullopt when every string is UTF-8 (JSON can carry it).
std::optional<std::string> first_text_not_utf8(const json& j, const std::string& path) {
    if (j.is_string()) {
        const auto& text = j.get_ref<const std::string&>();
        for (std::size_t i = 0; i < text.size();) {
            const Utf8Char c = decode_utf8(text, i);
            if (!c.valid)
                return fmt::format("{} (byte {}: {})", path, i, quote_input(std::string_view(text).substr(i, 1)));
            i += c.length;
        }
    } else if (j.is_object()) {
        for (const auto& [k, v] : j.items())
            if (auto bad = first_text_not_utf8(v, path.empty() ? k : path + "." + k)) return bad;
    } else if (j.is_array()) {
        for (std::size_t i = 0; i < j.size(); ++i)
            if (auto bad = first_text_not_utf8(j[i], fmt::format("{}[{}]", path, i))) return bad;
    }
    return std::nullopt;
}
json opt(const std::optional<int>& v) { return v ? json(*v) : json(nullptr); }

json adjustment_json(const Adjustment& a) {
    json obs = json::array();
    for (const auto& o : a.observations)
        obs.push_back({{"compass_course", o.compass_course}, {"deviation", o.deviation}, {"hk_ratio", opt(o.hk_ratio)},
                       {"source", o.source}, {"note", o.note}, {"fitted", o.fitted}, {"residual", o.residual}});
    json cor = json::array();
    for (const auto& c : a.correctors)
        cor.push_back({{"kind", c.kind}, {"count", opt(c.count)}, {"side", c.side}, {"position", c.position}, {"note", c.note}});
    return {{"uid", a.uid},
            {"date", a.date},
            {"place", a.place},
            {"latitude", opt(a.latitude)},
            {"longitude", opt(a.longitude)},
            {"adjuster", a.adjuster},
            {"H_nT", opt(a.H_nT)},
            {"Z_nT", opt(a.Z_nT)},
            {"coefficients", {{"A", a.A}, {"B", a.B}, {"C", a.C}, {"D", a.D}, {"E", a.E}}},
            {"std_errors", {{"A", opt(a.se_A)}, {"B", opt(a.se_B)}, {"C", opt(a.se_C)}, {"D", opt(a.se_D)}, {"E", opt(a.se_E)}}},
            {"lambda", opt(a.lambda)},
            {"lambda_mean", opt(a.lambda_mean)},
            {"lambda_std_error", opt(a.lambda_se)},
            {"M", a.M},
            {"N", a.N},
            {"U", a.U},
            {"V", a.V},
            {"residual_rms", a.residual_rms},
            {"sigma", opt(a.sigma)},
            {"correctors_text", a.correctors_text},
            {"note", a.note},
            {"source", a.source},
            {"software_version", a.software_version},
            {"recorded_utc", a.recorded_utc},
            {"observations", obs},
            {"correctors", cor}};
}

json actualization_json(const Actualization& a) {
    return {{"uid", a.uid},
            {"adjustment_uid", a.adjustment_uid},
            {"date", a.date},
            {"latitude", opt(a.latitude)},
            {"longitude", opt(a.longitude)},
            {"compass_course", a.compass_course},
            {"deviation", a.deviation},
            {"deviation_source", a.deviation_source},
            {"hk_method", a.hk_method},
            {"hk_detail", a.hk_detail},
            {"hk_ratio", a.hk_ratio},
            {"m_hk", a.m_hk},
            {"m_h", a.m_h},
            {"lambda", a.lambda},
            {"B", a.B},
            {"C", a.C},
            {"dB", a.dB},
            {"dC", a.dC},
            {"B_simplified", a.B_simplified},
            {"C_simplified", a.C_simplified},
            {"target_reading", a.target_reading},
            {"target_hk_ratio", a.target_hk_ratio},
            {"m_dB", opt(a.m_dB)},
            {"m_dC", opt(a.m_dC)},
            {"observer", a.observer},
            {"corrector_moves", a.corrector_moves},
            {"note", a.note},
            {"software_version", a.software_version},
            {"recorded_utc", a.recorded_utc}};
}

// ---- reading, strictly: every key checked for type; unknown keys refused.

struct Reader {
    const std::string& source;
    std::string where;  // e.g. "vessels[0].compasses[1]"

    [[noreturn]] void fail(const std::string& key, const std::string& why) const {
        throw InputError(why, source, 0, where.empty() ? key : where + "." + key);
    }
    const json& get(const json& o, const char* key) const {
        if (!o.contains(key)) fail(key, "missing");
        return o.at(key);
    }
    std::string str(const json& o, const char* key, bool required = true) const {
        if (!o.contains(key)) {
            if (required) fail(key, "missing");
            return {};
        }
        if (!o.at(key).is_string()) fail(key, "must be a string");
        return o.at(key).get<std::string>();
    }
    double num(const json& o, const char* key) const {
        const json& v = get(o, key);
        if (!v.is_number()) fail(key, "must be a number");
        const double d = v.get<double>();
        if (!std::isfinite(d)) fail(key, "must be finite");
        return d;
    }
    std::optional<double> opt_num(const json& o, const char* key) const {
        if (!o.contains(key) || o.at(key).is_null()) return std::nullopt;
        return num(o, key);
    }
    std::optional<int> opt_int(const json& o, const char* key) const {
        if (!o.contains(key) || o.at(key).is_null()) return std::nullopt;
        const json& v = o.at(key);
        if (!v.is_number_integer()) fail(key, "must be an integer");
        const auto i = v.get<long long>();
        if (i < 0 || i > 1000) fail(key, "must be between 0 and 1000");
        return static_cast<int>(i);
    }
    const json& arr(const json& o, const char* key) const {
        const json& v = get(o, key);
        if (!v.is_array()) fail(key, "must be an array");
        return v;
    }
    void only(const json& o, std::initializer_list<const char*> keys) const {
        if (!o.is_object()) fail("", "must be an object");
        for (auto it = o.begin(); it != o.end(); ++it) {
            bool ok = false;
            for (const char* k : keys) ok = ok || it.key() == k;
            if (!ok) fail(it.key(), "unknown key");
        }
    }
    Reader at(const std::string& sub) const { return {source, where.empty() ? sub : where + "." + sub}; }
};

Adjustment read_adjustment(const Reader& r, const json& j) {
    r.only(j, {"uid", "date", "place", "latitude", "longitude", "adjuster", "H_nT", "Z_nT", "coefficients", "std_errors",
               "lambda", "lambda_mean", "lambda_std_error", "M", "N", "U", "V", "residual_rms", "sigma", "correctors_text",
               "note", "source", "software_version", "recorded_utc", "observations", "correctors"});
    Adjustment a;
    a.uid = r.str(j, "uid");
    if (a.uid.size() != 32 || a.uid.find_first_not_of("0123456789abcdef") != std::string::npos)
        r.fail("uid", "must be 32 lowercase hex digits");
    a.date = r.str(j, "date");
    a.place = r.str(j, "place", false);
    a.latitude = r.opt_num(j, "latitude");
    a.longitude = r.opt_num(j, "longitude");
    a.adjuster = r.str(j, "adjuster", false);
    a.H_nT = r.opt_num(j, "H_nT");
    a.Z_nT = r.opt_num(j, "Z_nT");
    const Reader rc = r.at("coefficients");
    const json& c = r.get(j, "coefficients");
    rc.only(c, {"A", "B", "C", "D", "E"});
    a.A = rc.num(c, "A"), a.B = rc.num(c, "B"), a.C = rc.num(c, "C"), a.D = rc.num(c, "D"), a.E = rc.num(c, "E");
    if (j.contains("std_errors") && !j.at("std_errors").is_null()) {
        const Reader rs = r.at("std_errors");
        const json& se = j.at("std_errors");
        rs.only(se, {"A", "B", "C", "D", "E"});
        a.se_A = rs.opt_num(se, "A"), a.se_B = rs.opt_num(se, "B"), a.se_C = rs.opt_num(se, "C");
        a.se_D = rs.opt_num(se, "D"), a.se_E = rs.opt_num(se, "E");
    }
    a.lambda = r.opt_num(j, "lambda");
    a.lambda_mean = r.opt_num(j, "lambda_mean");
    a.lambda_se = r.opt_num(j, "lambda_std_error");
    a.M = r.num(j, "M"), a.N = r.num(j, "N"), a.U = r.num(j, "U"), a.V = r.num(j, "V");
    a.residual_rms = r.num(j, "residual_rms");
    a.sigma = r.opt_num(j, "sigma");
    a.correctors_text = r.str(j, "correctors_text", false);
    a.note = r.str(j, "note", false);
    a.source = r.str(j, "source", false);
    a.software_version = r.str(j, "software_version");
    a.recorded_utc = r.str(j, "recorded_utc");
    const json& obs = r.arr(j, "observations");
    for (std::size_t i = 0; i < obs.size(); ++i) {
        const Reader ro = r.at(fmt::format("observations[{}]", i));
        const json& o = obs[i];
        ro.only(o, {"compass_course", "deviation", "hk_ratio", "source", "note", "fitted", "residual"});
        a.observations.push_back({ro.num(o, "compass_course"), ro.num(o, "deviation"), ro.opt_num(o, "hk_ratio"),
                                  ro.str(o, "source", false), ro.str(o, "note", false), ro.num(o, "fitted"),
                                  ro.num(o, "residual")});
    }
    if (j.contains("correctors")) {
        const json& cs = r.arr(j, "correctors");
        for (std::size_t i = 0; i < cs.size(); ++i) {
            const Reader rr = r.at(fmt::format("correctors[{}]", i));
            const json& x = cs[i];
            rr.only(x, {"kind", "count", "side", "position", "note"});
            a.correctors.push_back({rr.str(x, "kind"), rr.opt_int(x, "count"), rr.str(x, "side", false),
                                    rr.str(x, "position", false), rr.str(x, "note", false)});
        }
    }
    return a;
}

Actualization read_actualization(const Reader& r, const json& j) {
    r.only(j, {"uid", "adjustment_uid", "date", "latitude", "longitude", "compass_course", "deviation",
               "deviation_source", "hk_method", "hk_detail", "hk_ratio", "m_hk", "m_h", "lambda", "B", "C", "dB", "dC",
               "B_simplified", "C_simplified", "target_reading", "target_hk_ratio", "m_dB", "m_dC", "observer",
               "corrector_moves", "note", "software_version", "recorded_utc"});
    Actualization a;
    a.uid = r.str(j, "uid");
    if (a.uid.size() != 32 || a.uid.find_first_not_of("0123456789abcdef") != std::string::npos)
        r.fail("uid", "must be 32 lowercase hex digits");
    a.adjustment_uid = r.str(j, "adjustment_uid");
    a.date = r.str(j, "date");
    a.latitude = r.opt_num(j, "latitude");
    a.longitude = r.opt_num(j, "longitude");
    a.compass_course = r.num(j, "compass_course");
    a.deviation = r.num(j, "deviation");
    a.deviation_source = r.str(j, "deviation_source", false);
    a.hk_method = r.str(j, "hk_method");
    a.hk_detail = r.str(j, "hk_detail", false);
    a.hk_ratio = r.num(j, "hk_ratio");
    a.m_hk = r.num(j, "m_hk");
    a.m_h = r.num(j, "m_h");
    a.lambda = r.num(j, "lambda");
    a.B = r.num(j, "B"), a.C = r.num(j, "C"), a.dB = r.num(j, "dB"), a.dC = r.num(j, "dC");
    a.B_simplified = r.num(j, "B_simplified"), a.C_simplified = r.num(j, "C_simplified");
    a.target_reading = r.num(j, "target_reading");
    a.target_hk_ratio = r.num(j, "target_hk_ratio");
    a.m_dB = r.opt_num(j, "m_dB");
    a.m_dC = r.opt_num(j, "m_dC");
    a.observer = r.str(j, "observer", false);
    a.corrector_moves = r.str(j, "corrector_moves", false);
    a.note = r.str(j, "note", false);
    a.software_version = r.str(j, "software_version");
    a.recorded_utc = r.str(j, "recorded_utc");
    return a;
}
}  // namespace

std::string Record::export_json(std::optional<std::int64_t> vessel_id) const {
    const Snapshot snapshot(*this);  // one consistent state, whatever writers do meanwhile
    json vs = json::array();
    bool found = !vessel_id;
    for (const Vessel& v : vessels()) {
        if (vessel_id && v.id != *vessel_id) continue;
        found = true;
        json cs = json::array();
        for (const Compass& c : compasses(v.id)) {
            json adj = json::array(), act = json::array();
            for (const auto& a : adjustments(c.id)) adj.push_back(adjustment_json(a));
            for (const auto& a : actualizations(c.id)) act.push_back(actualization_json(a));
            cs.push_back({{"name", c.name},
                          {"role", to_string(c.role)},
                          {"make", c.make},
                          {"serial", c.serial},
                          {"position", c.position},
                          {"adjustments", adj},
                          {"actualizations", act}});
        }
        vs.push_back({{"name", v.name}, {"imo", v.imo}, {"call_sign", v.call_sign}, {"note", v.note}, {"compasses", cs}});
    }
    if (!found) throw InputError("no such vessel in the record", "--vessel");
    json root = {{"format", format_name}, {"format_version", format_version}, {"vessels", vs}};
    // Text stored by another program (binnacle refuses it on the way in) may not be UTF-8, which JSON
    // cannot carry: refuse the export, naming the text, rather than replace or drop a byte of the record.
    if (const auto bad = first_text_not_utf8(root, ""))
        throw std::runtime_error(fmt::format(
            "the record holds text that is not UTF-8 at {}, which JSON cannot carry; binnacle never stores "
            "such text, so another program wrote it: correct it in the SQLite file, or export the other "
            "vessels one by one with --vessel",
            *bad));
    return root.dump(2) + "\n";
}

int Record::import_json(const std::string& text, const std::string& source) {
    const json root = parse_ordered_json(text, source);
    const Reader r{source, ""};
    r.only(root, {"format", "format_version", "vessels"});
    if (r.str(root, "format") != format_name) r.fail("format", fmt::format("must be \"{}\"", format_name));
    const json& fv = r.get(root, "format_version");
    if (!fv.is_number_integer() || fv.get<long long>() != format_version)
        r.fail("format_version", fmt::format("this binnacle reads format version {}", format_version));

    // Read and check everything before the first write.
    struct C {
        Compass c;
        std::vector<Adjustment> adj;
        std::vector<Actualization> act;
    };
    struct V {
        Vessel v;
        std::vector<C> cs;
    };
    std::vector<V> in;
    std::set<std::string> uids, names_without_imo, imos;
    const json& vs = r.arr(root, "vessels");
    for (std::size_t i = 0; i < vs.size(); ++i) {
        const Reader rv = r.at(fmt::format("vessels[{}]", i));
        const json& jv = vs[i];
        rv.only(jv, {"name", "imo", "call_sign", "note", "compasses"});
        V v;
        v.v.name = rv.str(jv, "name");
        v.v.imo = rv.str(jv, "imo", false);
        v.v.call_sign = rv.str(jv, "call_sign", false);
        v.v.note = rv.str(jv, "note", false);
        if (!v.v.imo.empty() && !imos.insert(v.v.imo).second) rv.fail("imo", "appears twice in the file");
        if (v.v.imo.empty() && !names_without_imo.insert(v.v.name).second) rv.fail("name", "appears twice in the file");
        const json& cs = rv.arr(jv, "compasses");
        for (std::size_t k = 0; k < cs.size(); ++k) {
            const Reader rc = rv.at(fmt::format("compasses[{}]", k));
            const json& jc = cs[k];
            rc.only(jc, {"name", "role", "make", "serial", "position", "adjustments", "actualizations"});
            C c;
            c.c.name = rc.str(jc, "name");
            try {
                c.c.role = compass_role_from(rc.str(jc, "role"));
            } catch (const InputError& e) {
                rc.fail("role", e.reason());
            }
            c.c.make = rc.str(jc, "make", false);
            c.c.serial = rc.str(jc, "serial", false);
            c.c.position = rc.str(jc, "position", false);
            const json& ja = rc.arr(jc, "adjustments");
            for (std::size_t m = 0; m < ja.size(); ++m) {
                c.adj.push_back(read_adjustment(rc.at(fmt::format("adjustments[{}]", m)), ja[m]));
                if (!uids.insert(c.adj.back().uid).second) rc.fail(fmt::format("adjustments[{}].uid", m), "appears twice");
            }
            const json& jt = rc.arr(jc, "actualizations");
            for (std::size_t m = 0; m < jt.size(); ++m) {
                c.act.push_back(read_actualization(rc.at(fmt::format("actualizations[{}]", m)), jt[m]));
                if (!uids.insert(c.act.back().uid).second) rc.fail(fmt::format("actualizations[{}].uid", m), "appears twice");
            }
            v.cs.push_back(std::move(c));
        }
        in.push_back(std::move(v));
    }

    Transaction tx(*this);
    for (std::size_t i = 0; i < in.size(); ++i) {
        auto& v = in[i];
        const std::string where = fmt::format("vessels[{}]", i);
        // Duplicates first, with their own message; any other fault of the vessel is reported as it is.
        for (const Vessel& existing : vessels()) {
            const bool same_imo = !v.v.imo.empty() && valid_imo(v.v.imo) && existing.imo == normalize_imo(v.v.imo);
            const bool same_name = v.v.imo.empty() && existing.imo.empty() && existing.name == v.v.name;
            if (same_imo || same_name)
                throw InputError(fmt::format("\"{}\"{} is in the record already (as #{}): import refuses duplicates; "
                                             "nothing was imported",
                                             v.v.name.substr(0, 60), same_imo ? " IMO " + existing.imo : "", existing.id),
                                 source, 0, where + (same_imo ? ".imo" : ".name"));
        }
        std::int64_t vid = 0;
        try {
            vid = add_vessel(v.v);
        } catch (const InputError& e) {
            throw InputError(e.reason(), source, 0, where + "." + (e.field().empty() ? "name" : e.field()));
        }
        for (std::size_t k = 0; k < v.cs.size(); ++k) {
            auto& c = v.cs[k];
            const std::string cw = fmt::format("{}.compasses[{}]", where, k);
            c.c.vessel_id = vid;
            std::int64_t cid = 0;
            try {
                cid = add_compass(c.c);
            } catch (const InputError& e) {
                throw InputError(e.reason(), source, 0, cw + "." + e.field());
            }
            for (std::size_t m = 0; m < c.adj.size(); ++m) {
                c.adj[m].compass_id = cid;
                try {
                    add_adjustment(c.adj[m]);
                } catch (const InputError& e) {
                    throw InputError(e.reason(), source, 0, fmt::format("{}.adjustments[{}].{}", cw, m, e.field()));
                } catch (const std::exception& e) {
                    throw InputError(fmt::format("cannot be stored ({})", e.what()), source, 0,
                                     fmt::format("{}.adjustments[{}].uid", cw, m));
                }
            }
            for (std::size_t m = 0; m < c.act.size(); ++m) {
                c.act[m].compass_id = cid;
                try {
                    add_actualization(c.act[m]);
                } catch (const InputError& e) {
                    throw InputError(e.reason(), source, 0, fmt::format("{}.actualizations[{}].{}", cw, m, e.field()));
                } catch (const std::exception& e) {
                    throw InputError(fmt::format("cannot be stored ({})", e.what()), source, 0,
                                     fmt::format("{}.actualizations[{}].uid", cw, m));
                }
            }
        }
    }
    tx.commit();
    return static_cast<int>(in.size());
}

}  // namespace binnacle
