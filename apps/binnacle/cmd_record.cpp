// The compass record: binnacle vessel|compass|swing|history|export|import|status (docs/record.md).
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "binnacle/core/analysis.hpp"
#include "binnacle/core/angle.hpp"
#include "binnacle/ship/correction.hpp"
#include "binnacle/record/entries.hpp"
#include "binnacle/record/record.hpp"
#include "binnacle/core/swing_csv.hpp"
#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/core/text.hpp"
#include "commands.hpp"
#include "corrector_input.hpp"
#include "report.hpp"
#include "single_course_inputs.hpp"
#include "swing_gnss.hpp"

namespace binnacle::cli {

// Record text in the text listings goes through quote_input (core/text.hpp): a name holding a bidirectional
// control or an escape sequence (from an older record, or written by another program) is never printed raw.
// The JSON output keeps the stored text exactly (JSON escapes the control characters itself); a byte that
// is not UTF-8 (which the record refuses, but another program may have stored) becomes U+FFFD there.

using json = nlohmann::ordered_json;

std::string record_path(const std::string& db_option) {
    return db_option.empty() ? default_record_path() : db_option;
}

void add_db_option(CLI::App* cmd, std::string& db) {
    cmd->add_option("--db", db,
                    "the record file (default $BINNACLE_DB, else $XDG_DATA_HOME/binnacle/binnacle.db, else "
                    "~/.local/share/binnacle/binnacle.db)")->check(names_file());
}

namespace {

json vessel_json(const Vessel& v) {
    return {{"id", v.id}, {"name", v.name}, {"imo", v.imo}, {"call_sign", v.call_sign}, {"note", v.note}};
}
json compass_json(const Compass& c) {
    return {{"id", c.id},     {"name", c.name},     {"role", to_string(c.role)},
            {"make", c.make}, {"serial", c.serial}, {"position", c.position}};
}
json optnum(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

std::string opt_text(const std::optional<double>& v, int decimals, const char* unit = "") {
    return v ? format_number(*v, decimals) + unit : std::string("-");
}

}  // namespace

// ---- vessel -------------------------------------------------------------------------------------

Runner add_vessel(CLI::App& app) {
    struct O {
        std::string db, name, imo, call_sign, note, key;
        bool json = false;
    };
    auto o = std::make_shared<O>();
    CLI::App* cmd = app.add_subcommand("vessel", "the vessels in the compass record: add, list, show");
    cmd->require_subcommand(1);
    CLI::App* add = cmd->add_subcommand("add", "add a vessel");
    add->add_option("--name", o->name, "the vessel's name")->required();
    add->add_option("--imo", o->imo, "IMO number, 7 digits with its check digit (e.g. 9074729)");
    add->add_option("--call-sign", o->call_sign, "radio call sign");
    add->add_option("--note", o->note, "free text");
    CLI::App* list = cmd->add_subcommand("list", "list the vessels");
    CLI::App* show = cmd->add_subcommand("show", "one vessel and its compasses");
    show->add_option("VESSEL", o->key, "name, IMO number or #id")->required();
    for (auto* c : {add, list, show}) {
        add_db_option(c, o->db);
        c->add_flag("--json", o->json, "print JSON");
    }
    describe(*cmd,
             "  binnacle vessel add --name \"Example\" --imo 9074729 --call-sign SQXY\n"
             "  binnacle vessel list\n"
             "  binnacle vessel show 9074729 --json\n");
    describe(*add,
             "  binnacle vessel add --name \"Example\" --imo 9074729 --call-sign SQXY\n"
             "  binnacle vessel add --name \"Training ship\" --note \"no IMO number\" --db class.db\n"
             "The vessel is then named by its name, its IMO number or #id in every other command.\n");
    describe(*list, "  binnacle vessel list\n  binnacle vessel list --json --db /media/usb/binnacle.db\n");
    describe(*show, "  binnacle vessel show 9074729\n  binnacle vessel show \"Example\" --json\n  binnacle vessel show '#1'\n");
    return [o, add, list, show]() {
        const std::string path = record_path(o->db);
        if (add->parsed()) {
            Record r(path, Record::Mode::read_write);
            Record::Transaction tx(r);
            Vessel v{0, o->name, o->imo, o->call_sign, o->note};
            const auto id = r.add_vessel(v);
            tx.commit();
            const Vessel stored = r.find_vessel("#" + std::to_string(id));
            write_output("", o->json ? vessel_json(stored).dump(2, ' ', false, json::error_handler_t::replace) + "\n"
                                     : fmt::format("added vessel #{} \"{}\"{} to {}\n", id, quote_input(stored.name),
                                                   stored.imo.empty() ? "" : " IMO " + stored.imo, path));
            return exit_ok;
        }
        const Record r(path, Record::Mode::read_only);
        if (list->parsed()) {
            const auto vs = r.vessels();
            if (o->json) {
                json a = json::array();
                for (const auto& v : vs) a.push_back(vessel_json(v));
                write_output("", a.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
            } else {
                std::string t = vs.empty() ? fmt::format("no vessels in {} yet (binnacle vessel add)\n", path) : "";
                for (const auto& v : vs)
                    t += fmt::format("#{:<4} {:<30} {:<12} {}\n", v.id, quote_input(v.name), v.imo.empty() ? "-" : "IMO " + v.imo,
                                     quote_input(v.call_sign));
                write_output("", t);
            }
            return exit_ok;
        }
        (void)show;
        const Vessel v = r.find_vessel(o->key);
        const auto cs = r.compasses(v.id);
        if (o->json) {
            json j = vessel_json(v);
            json a = json::array();
            for (const auto& c : cs) a.push_back(compass_json(c));
            j["compasses"] = a;
            write_output("", j.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
        } else {
            std::string t = fmt::format("#{} {}{}{}\n", v.id, quote_input(v.name), v.imo.empty() ? "" : ", IMO " + v.imo,
                                        v.call_sign.empty() ? "" : ", call sign " + quote_input(v.call_sign));
            if (!v.note.empty()) t += "  " + quote_input(v.note) + "\n";
            if (cs.empty()) t += "  no compasses yet (binnacle compass add)\n";
            for (const auto& c : cs)
                t += fmt::format("  compass #{} \"{}\" ({}){}{}{}\n", c.id, quote_input(c.name), to_string(c.role),
                                 c.make.empty() ? "" : ", " + quote_input(c.make), c.serial.empty() ? "" : ", s/n " + quote_input(c.serial),
                                 c.position.empty() ? "" : ", " + quote_input(c.position));
            write_output("", t);
        }
        return exit_ok;
    };
}

// ---- compass ------------------------------------------------------------------------------------

Runner add_compass_cmd(CLI::App& app) {
    struct O {
        std::string db, vessel, name, role = "standard", make, serial, position;
        bool json = false;
    };
    auto o = std::make_shared<O>();
    CLI::App* cmd = app.add_subcommand("compass", "the compasses of a vessel: add, list");
    cmd->require_subcommand(1);
    CLI::App* add = cmd->add_subcommand("add", "add a compass to a vessel");
    add->add_option("--vessel", o->vessel, "name, IMO number or #id")->required();
    add->add_option("--name", o->name, "what the crew calls it, e.g. standard (default: the role)");
    add->add_option("--role", o->role, "standard, steering or spare (default standard)")
        ->check(CLI::IsMember({"standard", "steering", "spare"}));
    add->add_option("--make", o->make, "maker and model");
    add->add_option("--serial", o->serial, "serial number");
    add->add_option("--position", o->position, "where it is, e.g. monkey island");
    CLI::App* list = cmd->add_subcommand("list", "list a vessel's compasses");
    list->add_option("--vessel", o->vessel, "name, IMO number or #id")->required();
    for (auto* c : {add, list}) {
        add_db_option(c, o->db);
        c->add_flag("--json", o->json, "print JSON");
    }
    describe(*cmd,
             "  binnacle compass add --vessel 9074729 --role standard --make \"Cassens & Plath\" --position \"monkey island\"\n"
             "  binnacle compass list --vessel 9074729\n");
    describe(*add,
             "  binnacle compass add --vessel 9074729 --role standard --make \"Cassens & Plath\" --position \"monkey island\"\n"
             "  binnacle compass add --vessel 9074729 --role steering --name wheelhouse --serial 4711\n");
    describe(*list, "  binnacle compass list --vessel 9074729\n  binnacle compass list --vessel \"Example\" --json\n");
    return [o, add]() {
        const std::string path = record_path(o->db);
        if (add->parsed()) {
            Record r(path, Record::Mode::read_write);
            Record::Transaction tx(r);
            const Vessel v = r.find_vessel(o->vessel);
            Compass c;
            c.vessel_id = v.id;
            c.role = compass_role_from(o->role);
            c.name = o->name.empty() ? o->role : o->name;
            c.make = o->make, c.serial = o->serial, c.position = o->position;
            c.id = r.add_compass(c);
            tx.commit();
            write_output("", o->json ? compass_json(c).dump(2, ' ', false, json::error_handler_t::replace) + "\n"
                                     : fmt::format("added compass #{} \"{}\" ({}) to {}\n", c.id, quote_input(c.name), o->role, quote_input(v.name)));
            return exit_ok;
        }
        const Record r(path, Record::Mode::read_only);
        const Vessel v = r.find_vessel(o->vessel);
        const auto cs = r.compasses(v.id);
        if (o->json) {
            json a = json::array();
            for (const auto& c : cs) a.push_back(compass_json(c));
            write_output("", a.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
        } else {
            std::string t = cs.empty() ? "no compasses yet (binnacle compass add)\n" : "";
            for (const auto& c : cs)
                t += fmt::format("#{:<4} {:<20} {:<9} {} {}\n", c.id, quote_input(c.name), to_string(c.role), quote_input(c.make),
                                 quote_input(c.position));
            write_output("", t);
        }
        return exit_ok;
    };
}

// ---- swing record -------------------------------------------------------------------------------

Runner add_swing(CLI::App& app) {
    struct O {
        std::string db, input, vessel, compass, date, place, adjuster, correctors_text, source, note, correctors_file;
        std::optional<double> lat, lon, h_nt, z_nt;
        std::vector<std::string> correctors;
        bool json = false;
        bool gnss = false;
        GnssSwingInputs gnss_in;
    };
    auto o = std::make_shared<O>();
    CLI::App* cmd = app.add_subcommand("swing", "full adjustments: analyse a swing and keep it in the record; the GNSS swing");
    cmd->require_subcommand(1);
    CLI::App* rec = cmd->add_subcommand("record", "analyse a swing CSV and store it as the compass's full adjustment");
    rec->add_option("INPUT", o->input, "swing CSV (as for binnacle analyze), or with --gnss the legs CSV of binnacle "
                                       "swing gnss; - for stdin")->required();
    rec->add_option("--vessel", o->vessel, "name, IMO number or #id")->required();
    rec->add_option("--compass", o->compass, "compass name or #id (default: the vessel's standard compass)");
    rec->add_option("--date", o->date, "date of the swing, YYYY-MM-DD (default today)");
    rec->add_option("--place", o->place, "where, e.g. Szczecin swinging ground");
    rec->add_option("--lat", o->lat, "latitude, degrees north positive")->check(finite_range(-90.0, 90.0));
    rec->add_option("--lon", o->lon, "longitude, degrees east positive")->check(finite_range(-180.0, 180.0));
    rec->add_option("--adjuster", o->adjuster, "who adjusted and swung");
    rec->add_option("--h-nt", o->h_nt, "Earth's H at the place, nT")->check(finite_positive());
    rec->add_option("--z-nt", o->z_nt, "Earth's Z at the place, nT (down positive)");
    rec->add_option("--corrector", o->correctors,
                    "corrector state after adjustment, KIND;COUNT;SIDE;POSITION[;NOTE], repeatable, e.g. "
                    "\"B magnets;2;red forward;tray 3\"");
    rec->add_option("--correctors-text", o->correctors_text, "corrector state in free text");
    rec->add_option("--correctors-file", o->correctors_file,
                    "corrector state after adjustment as the JSON of examples/correctors.json (what binnacle correct "
                    "--new-correctors writes); with --corrector, both are kept")->check(names_file());
    rec->add_option("--source", o->source, "how the deviations were found (for lines without a source column)");
    rec->add_option("--note", o->note, "free text");
    rec->add_flag("--gnss", o->gnss,
                  "INPUT is the legs of a GNSS swing (binnacle swing gnss): the legs' deviations from the velocity "
                  "circle are the observations, the current and the speed go in the note; needs --variation");
    CLI::Option* gnss_variation = add_gnss_swing_options(rec, o->gnss_in, false);
    add_db_option(rec, o->db);
    rec->add_flag("--json", o->json, "print JSON");
    describe(*rec,
             "  binnacle swing record examples/swing.csv --vessel 9074729 --compass standard --date 2026-11-28 \\\n"
             "      --place \"Szczecin\" --adjuster \"J. Kowalski\" --corrector \"B magnets;2;red forward;tray 3\"\n"
             "  binnacle swing record check-swing.csv --vessel 9074729 --correctors-file new-correctors.json\n"
             "  binnacle swing record examples/gnss_legs.csv --gnss --variation 4.5E --vessel 9074729 --date 2026-05-02\n");
    const Runner gnss_run = add_swing_gnss(cmd);
    CLI::App* gnss_cmd = cmd->get_subcommand("gnss");
    describe(*cmd,
             "  binnacle swing record examples/swing.csv --vessel 9074729 --compass standard --date 2026-11-28 \\\n"
             "      --place \"Szczecin\" --adjuster \"J. Kowalski\" --corrector \"B magnets;2;red forward;tray 3\"\n"
             "  binnacle swing record check-swing.csv --vessel 9074729 --correctors-file new-correctors.json\n"
             "Record the swing made at the end of a full adjustment (binnacle adjust), with H_k/H on each heading: its\n"
             "λ, A, D, E and M, N, U, V are what the single-course method restores B and C from.\n"
             "  binnacle swing record examples/gnss_legs.csv --gnss --variation 4.5E --vessel 9074729 --date 2026-05-02\n"
             "A GNSS swing (no gyro; binnacle swing gnss) is kept like any swing: its legs' deviations, the\n"
             "coefficients and standard errors of the joint fit, and the current and the speed in the note.\n");
    return [o, rec, gnss_variation, gnss_run, gnss_cmd]() {
        if (gnss_cmd->parsed()) return gnss_run();
        const std::string date = o->date.empty() ? iso_date_from_days(today_days()) : o->date;
        (void)days_from_iso_date(date, "--date");
        std::vector<Observation> obs;
        SwingAnalysis an;
        std::string gnss_note;
        if (o->gnss) {
            if (gnss_variation->count() == 0)
                throw InputError("a GNSS swing needs the variation (4.5E, 2W, -2 or WMM)", "--variation");
            std::optional<GeoPosition> where;
            if (o->lat.has_value() != o->lon.has_value())
                throw InputError("give both --lat and --lon, or neither", o->lat ? "--lon" : "--lat");
            if (o->lat) where = GeoPosition{*o->lat, *o->lon};
            const GnssSwingRun run =
                run_gnss_swing(o->input, o->gnss_in, where, decimal_year_from_date(date));
            obs = gnss_swing_observations(run);
            an = run.swing.swing;
            an.warnings = run.swing.warnings;
            an.warnings.insert(an.warnings.begin(), run.variation.warnings.begin(), run.variation.warnings.end());
            gnss_note = gnss_swing_note(run);
        } else {
            for (const char* only : {"--variation", "--data-dir", "--reference", "--cog-sd", "--sog-sd",
                                     "--speed-sd", "--compass-sd"})
                if (rec->count(only) > 0) throw InputError("only with --gnss (a GNSS swing's legs)", only);
            const std::string text = read_input(o->input);
            std::istringstream in(text);
            obs = read_swing_csv(in, display_name(o->input));
            try {
                an = analyze_swing(obs);
            } catch (const InputError& e) {
                throw e.with_context(display_name(o->input), 0, "");
            }
        }
        std::vector<CorrectorState> correctors;
        if (!o->correctors_file.empty())
            for (CorrectorState& st : corrector_states(load_corrector_settings(o->correctors_file))) correctors.push_back(std::move(st));
        for (const auto& c : o->correctors) correctors.push_back(parse_corrector_state(c, "--corrector"));
        Adjustment a = adjustment_from_swing(obs, an, o->source);
        a.date = date;
        a.correctors = std::move(correctors);
        const CoefficientsDeg c{a.A, a.B, a.C, a.D, a.E};
        a.place = o->place, a.adjuster = o->adjuster, a.latitude = o->lat, a.longitude = o->lon;
        a.H_nT = o->h_nt, a.Z_nT = o->z_nt;
        a.correctors_text = o->correctors_text;
        a.note = gnss_note.empty() ? o->note : o->note.empty() ? gnss_note : o->note + "\n" + gnss_note;
        a.source = display_name(o->input);
        Record r(record_path(o->db), Record::Mode::read_write);
        Record::Transaction tx(r);
        const Vessel v = r.find_vessel(o->vessel);
        const Compass cp = r.find_compass(v.id, o->compass);
        a.compass_id = cp.id;
        const auto id = r.add_adjustment(a);
        tx.commit();
        if (o->json) {
            write_output("", json({{"adjustment_id", id}, {"vessel", v.name}, {"compass", cp.name}, {"date", a.date},
                                   {"coefficients", to_json(c)}, {"lambda", optnum(a.lambda)},
                                   {"residual_rms", a.residual_rms}, {"warnings", an.warnings}})
                                 .dump(2, ' ', false, json::error_handler_t::replace) + "\n");
        } else {
            std::string t = fmt::format("stored full adjustment #{} of {} / {} ({}): A {}°, B {}°, C {}°, D {}°, E {}°, "
                                        "lambda {}, residual RMS {:.2f}°\n",
                                        id, quote_input(v.name), quote_input(cp.name), a.date, format_number(a.A, 2, true),
                                        format_number(a.B, 2, true), format_number(a.C, 2, true),
                                        format_number(a.D, 2, true), format_number(a.E, 2, true),
                                        opt_text(a.lambda, 4), a.residual_rms);
            for (const auto& w : an.warnings) t += "warning: " + w + "\n";
            write_output("", t);
        }
        return exit_ok;
    };
}

// ---- history ------------------------------------------------------------------------------------

Runner add_history(CLI::App& app) {
    struct O {
        std::string db, vessel, compass;
        bool json = false;
    };
    auto o = std::make_shared<O>();
    CLI::App* cmd = app.add_subcommand("history", "the full adjustments and actualizations of a vessel's compasses");
    cmd->add_option("--vessel", o->vessel, "name, IMO number or #id")->required();
    cmd->add_option("--compass", o->compass, "only this compass (name or #id)");
    add_db_option(cmd, o->db);
    cmd->add_flag("--json", o->json, "print JSON");
    describe(*cmd, "  binnacle history --vessel 9074729\n  binnacle history --vessel 9074729 --compass standard --json\n");
    return [o]() {
        const Record r(record_path(o->db), Record::Mode::read_only);
        const Record::Snapshot snapshot(r);
        const Vessel v = r.find_vessel(o->vessel);
        std::vector<Compass> cs;
        if (o->compass.empty()) cs = r.compasses(v.id);
        else cs.push_back(r.find_compass(v.id, o->compass));
        json jc = json::array();
        std::string t = fmt::format("{}{}\n", quote_input(v.name), v.imo.empty() ? "" : " (IMO " + v.imo + ")");
        for (const auto& c : cs) {
            struct Event {
                json j;
                std::string text;
            };
            std::vector<Event> adjustment_ev, actualization_ev;
            const CompassHistory history = compass_history(r, c.id);
            for (const auto& a : history.adjustments) {
                json j = {{"type", "adjustment"}, {"id", a.id}, {"uid", a.uid}, {"date", a.date}, {"place", a.place},
                          {"adjuster", a.adjuster},
                          {"coefficients", {{"A", a.A}, {"B", a.B}, {"C", a.C}, {"D", a.D}, {"E", a.E}}},
                          {"lambda", optnum(a.lambda)}, {"residual_rms", a.residual_rms},
                          {"observations", a.observations.size()}, {"software_version", a.software_version}};
                adjustment_ev.push_back({j,
                              fmt::format("  {}  full adjustment #{}{}: A {}° B {}° C {}° D {}° E {}°, lambda {}, "
                                          "{} observations, RMS {:.2f}°{}\n",
                                          a.date, a.id, a.place.empty() ? "" : " at " + quote_input(a.place),
                                          format_number(a.A, 2, true), format_number(a.B, 2, true),
                                          format_number(a.C, 2, true), format_number(a.D, 2, true),
                                          format_number(a.E, 2, true), opt_text(a.lambda, 4), a.observations.size(),
                                          a.residual_rms, a.adjuster.empty() ? "" : ", by " + quote_input(a.adjuster))});
            }
            for (const auto& a : history.actualizations) {
                json j = {{"type", "actualization"}, {"id", a.id}, {"uid", a.uid}, {"adjustment_uid", a.adjustment_uid},
                          {"date", a.date}, {"compass_course", a.compass_course}, {"deviation", a.deviation},
                          {"hk_ratio", a.hk_ratio}, {"B", a.B}, {"C", a.C}, {"dB", a.dB}, {"dC", a.dC},
                          {"target_reading", a.target_reading}, {"m_dB", optnum(a.m_dB)}, {"m_dC", optnum(a.m_dC)},
                          {"observer", a.observer}, {"software_version", a.software_version}};
                actualization_ev.push_back({j,
                              fmt::format("  {}  actualization #{} on {} (deviation {}): B {}° C {}°, dB {}° dC {}°, "
                                          "target {}{}{}\n",
                                          a.date, a.id, format_course(Course::from_degrees(a.compass_course)),
                                          format_correction(Correction::from_degrees(a.deviation), 1),
                                          format_number(a.B, 2, true), format_number(a.C, 2, true),
                                          format_number(a.dB, 2, true), format_number(a.dC, 2, true),
                                          format_course(Course::from_degrees(a.target_reading)),
                                          a.m_dB ? fmt::format(", m {:.2f}°/{:.2f}°", *a.m_dB, a.m_dC.value_or(0)) : "",
                                          a.observer.empty() ? "" : ", by " + quote_input(a.observer))});
            }
            json h = json::array();
            t += fmt::format(" compass \"{}\" ({})\n", quote_input(c.name), to_string(c.role));
            if (history.events.empty()) t += "  nothing recorded yet\n";
            for (const HistoryEvent& k : history.events) {
                const Event& e = (k.kind == HistoryEvent::Kind::adjustment ? adjustment_ev : actualization_ev)[k.index];
                h.push_back(e.j);
                t += e.text;
            }
            json cj = compass_json(c);
            cj["history"] = h;
            jc.push_back(cj);
        }
        if (o->json) {
            json j = {{"vessel", vessel_json(v)}, {"compasses", jc}};
            write_output("", j.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
        } else {
            write_output("", t);
        }
        return exit_ok;
    };
}

// ---- export / import ----------------------------------------------------------------------------

Runner add_export(CLI::App& app) {
    struct O {
        std::string db, vessel, output;
    };
    auto o = std::make_shared<O>();
    CLI::App* cmd = app.add_subcommand("export", "the whole record, or one vessel, as JSON");
    cmd->add_option("--vessel", o->vessel, "only this vessel (name, IMO number or #id)");
    cmd->add_option("-o,--output", o->output, "write to this file (atomically) instead of standard output")->check(names_file());
    add_db_option(cmd, o->db);
    describe(*cmd, "  binnacle export -o record.json\n  binnacle export --vessel 9074729 > example.json\n");
    return [o]() {
        const Record r(record_path(o->db), Record::Mode::read_only);
        std::optional<std::int64_t> id;
        if (!o->vessel.empty()) id = r.find_vessel(o->vessel).id;
        write_output(o->output, r.export_json(id));
        return exit_ok;
    };
}

Runner add_import(CLI::App& app) {
    struct O {
        std::string db, input;
    };
    auto o = std::make_shared<O>();
    CLI::App* cmd = app.add_subcommand("import", "add the vessels of an export file to the record (all or nothing)");
    cmd->add_option("INPUT", o->input, "a file written by binnacle export; - for stdin")->required();
    add_db_option(cmd, o->db);
    describe(*cmd, "  binnacle import record.json --db /media/usb/binnacle.db\n");
    return [o]() {
        const std::string text = read_input(o->input);
        Record r(record_path(o->db), Record::Mode::read_write);
        const int n = r.import_json(text, display_name(o->input));
        write_output("", fmt::format("imported {} vessel{} into {}\n", n, n == 1 ? "" : "s", r.path()));
        return exit_ok;
    };
}

// ---- status -------------------------------------------------------------------------------------

Runner add_status(CLI::App& app) {
    struct O {
        std::string db, vessel, date;
        StatusOptions s;
        bool json = false;
    };
    auto o = std::make_shared<O>();
    CLI::App* cmd = app.add_subcommand("status", "is each compass's deviation table still valid, and what is due");
    cmd->add_option("--vessel", o->vessel, "name, IMO number or #id")->required();
    cmd->add_option("--date", o->date, "judge as of this date, YYYY-MM-DD (default today)");
    cmd->add_option("--actualization-period", o->s.actualization_period_years,
                    "years a table stays good after a check (default 1)")
        ->check(finite_range(0.01, 20.0));
    cmd->add_option("--adjustment-period", o->s.adjustment_period_years,
                    "years after which a full adjustment is due (default 2)")
        ->check(finite_range(0.01, 20.0));
    cmd->add_option("--max-prolongation", o->s.max_prolongation_years,
                    "years a table may be prolonged by actualizations at most (default 5, the seed's 4–5)")
        ->check(finite_range(0.01, 20.0));
    cmd->add_option("--drift-limit", o->s.drift_limit_deg, "warn above this |dB| or |dC|, degrees (default 2)")
        ->check(finite_range(0.0, 90.0));
    cmd->add_option("--accuracy-limit", o->s.accuracy_limit_deg, "warn above this m_dB or m_dC, degrees (default 1)")
        ->check(finite_range(0.0, 90.0));
    add_db_option(cmd, o->db);
    cmd->add_flag("--json", o->json, "print JSON");
    describe(*cmd, "  binnacle status --vessel 9074729\n  binnacle status --vessel 9074729 --adjustment-period 5 --json\n");
    return [o]() {
        StatusOptions so = o->s;
        so.today_days = o->date.empty() ? today_days() : days_from_iso_date(o->date, "--date");
        const Record r(record_path(o->db), Record::Mode::read_only);
        const Record::Snapshot snapshot(r);
        const Vessel v = r.find_vessel(o->vessel);
        const auto st = record_status(r, v.id, so);
        if (o->json) {
            json a = json::array();
            for (const auto& s : st) {
                json j = compass_json(s.compass);
                j["state"] = s.state;
                j["valid_until"] = s.valid_until.empty() ? json(nullptr) : json(s.valid_until);
                j["last_adjustment"] = s.last_adjustment ? json(s.last_adjustment->date) : json(nullptr);
                j["last_actualization"] = s.last_actualization ? json(s.last_actualization->date) : json(nullptr);
                j["adjustment_age_years"] = optnum(s.adjustment_age_years);
                j["actualization_age_years"] = optnum(s.actualization_age_years);
                j["warnings"] = s.warnings;
                a.push_back(j);
            }
            write_output("", json({{"vessel", vessel_json(v)}, {"date", iso_date_from_days(so.today_days)}, {"compasses", a}})
                                 .dump(2, ' ', false, json::error_handler_t::replace) + "\n");
            return exit_ok;
        }
        std::string t = fmt::format("{} — status on {}\n", quote_input(v.name), iso_date_from_days(so.today_days));
        if (st.empty()) t += "  no compasses yet (binnacle compass add)\n";
        for (const auto& s : st) {
            t += fmt::format(" compass \"{}\" ({}): {}", quote_input(s.compass.name), to_string(s.compass.role), s.state);
            if (!s.valid_until.empty()) t += fmt::format(", table good until {}", s.valid_until);
            t += "\n";
            if (s.last_adjustment)
                t += fmt::format("   last full adjustment {} ({:.1f} years ago)\n", s.last_adjustment->date,
                                 *s.adjustment_age_years);
            if (s.last_actualization)
                t += fmt::format("   last actualization  {} ({:.1f} years ago) on {}, dB {}°, dC {}°\n",
                                 s.last_actualization->date, *s.actualization_age_years,
                                 format_course(Course::from_degrees(s.last_actualization->compass_course)),
                                 format_number(s.last_actualization->dB, 2, true),
                                 format_number(s.last_actualization->dC, 2, true));
            for (const auto& w : s.warnings) t += "   warning: " + w + "\n";
        }
        write_output("", t);
        return exit_ok;
    };
}

}  // namespace binnacle::cli
