// binnacle card: the printed deviation card of a compass, from the record (docs/card.md).
#include <unistd.h>

#include <cctype>
#include <filesystem>

#include <fmt/format.h>

#include "binnacle/render/deviation_card.hpp"
#include "binnacle/record/record.hpp"
#include "commands.hpp"
#include "single_course_inputs.hpp"

namespace binnacle::cli {

namespace {

/// pdf, svg or png from the output file's extension; nullopt for another or none.
std::optional<CardFormat> format_from_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (ext == ".pdf") return CardFormat::pdf;
    if (ext == ".svg") return CardFormat::svg;
    if (ext == ".png") return CardFormat::png;
    return std::nullopt;
}

}  // namespace

Runner add_card(CLI::App& app) {
    struct O {
        std::string db, vessel, compass, format, paper = "a4", output, date;
        double step = 15;
    };
    auto o = std::make_shared<O>();
    CLI::App* cmd = app.add_subcommand("card", "the printed deviation card to post by the compass (PDF, SVG or PNG)");
    cmd->add_option("--vessel", o->vessel, "name, IMO number or #id")->required();
    cmd->add_option("--compass", o->compass, "compass name or #id (default: the vessel's standard or only compass)");
    cmd->add_option("--format", o->format, "pdf, svg or png (default: from -o's extension, else pdf)")
        ->check(one_of({to_string(CardFormat::pdf), to_string(CardFormat::svg), to_string(CardFormat::png)}));
    cmd->add_option("--paper", o->paper, "a4 (default) or letter; portrait")
        ->check(one_of({to_string(Paper::a4), to_string(Paper::letter)}));
    cmd->add_option("--step", o->step, "the table's step of compass course: 15 (default, 24 rows) or 10 (36 rows)")
        ->check(one_of({"15", "10"}));
    cmd->add_option("--date", o->date, "the date printed, and the validity judged on it, YYYY-MM-DD (default today)");
    cmd->add_option("-o,--output", o->output,
                    "write to this file (atomically) instead of standard output; PDF and PNG are not written to a terminal")->check(names_file());
    add_db_option(cmd, o->db);
    describe(*cmd,
             "  binnacle card --vessel 9074729 -o card.pdf                  # A4, every 15 degrees\n"
             "  binnacle card --vessel Example --compass steering --step 10 --paper letter -o steering.pdf\n"
             "  binnacle card --vessel 9074729 --format svg > card.svg        # real text, for a browser\n"
             "  binnacle card --vessel 9074729 -o card.png                  # 150 dpi\n"
             "From the compass's latest full adjustment (binnacle swing record) and the actualizations since. Print it\n"
             "at 100 % scale (no \"fit to page\"), sign it, and post it by the compass.\n");
    return [o]() {
        CardFormat format = CardFormat::pdf;
        if (!o->format.empty()) format = card_format_from(o->format, "--format");
        else if (const auto f = format_from_extension(o->output)) format = *f;
        const Paper paper = paper_from(o->paper, "--paper");
        if (!(o->step == 15.0 || o->step == 10.0))
            throw InputError(fmt::format("the card's step must be 15 or 10 degrees, not {:g}", o->step), "--step");
        CardOptions opt;
        opt.step_deg = o->step;
        opt.status.today_days = o->date.empty() ? today_days() : days_from_date(o->date, "--date");
        const bool to_stdout = o->output.empty() || o->output == "-";
        if (to_stdout && format != CardFormat::svg && ::isatty(STDOUT_FILENO))
            throw InputError(fmt::format("refusing to write a {} to the terminal: give -o FILE or redirect the output "
                                         "(binnacle card ... > card.{})",
                                         to_string(format) == "pdf" ? "PDF" : "PNG", to_string(format)),
                             "--output");
        std::string bytes;
        {
            // The process ends after this: free cairo's and fontconfig's caches however the card went, so
            // that LeakSanitizer (the asan preset) sees a clean exit.
            struct ReleaseFonts {
                ~ReleaseFonts() { release_font_caches(); }
            } release_fonts;
            const Record r(record_path(o->db), Record::Mode::read_only);
            const Vessel v = r.find_vessel(o->vessel);
            const Compass c = r.find_compass(v.id, o->compass);
            const DeviationCard card =
                blame(fmt::format("vessel \"{}\", compass \"{}\"", v.name, c.name),
                      [&] { return card_from_record(r, v.id, c.id, opt); });
            bytes = render_card(card, format, paper);
        }
        write_output(o->output, bytes);
        return exit_ok;
    };
}

}  // namespace binnacle::cli
