// binnacle study single-course: the verification study of docs/single-course.md, reproducible.
#include <fmt/format.h>

#include "binnacle/simulation/study.hpp"
#include "commands.hpp"

namespace binnacle::cli {

namespace {
struct StudyCliOptions {
    StudyOptions study;
    std::string update;
    std::string output;
};

constexpr const char* begin_mark = "<!-- study:begin -->";
constexpr const char* end_mark = "<!-- study:end -->";
}  // namespace

Runner add_study(CLI::App& app) {
    auto o = std::make_shared<StudyCliOptions>();
    CLI::App* cmd = app.add_subcommand("study", "reproducible verification studies (Markdown)");
    CLI::App* sc = cmd->add_subcommand("single-course", "the single-course method against the simulator, every course");
    cmd->require_subcommand(1);
    sc->add_option("--trials", o->study.trials, "Monte Carlo trials per course (default 2000)")
        ->check(CLI::Range(10L, 1000000L));
    sc->add_option("--seed", o->study.seed, "random seed (default 1)");
    sc->add_option("--step", o->study.step_deg, "course step, degrees (default 5)")->check(finite_range(1.0, 90.0));
    sc->add_option("--update", o->update,
                   "replace the part between <!-- study:begin --> and <!-- study:end --> of this Markdown file")
        ->check(names_file());
    sc->add_option("-o,--output", o->output, "write to this file (atomically) instead of standard output")->check(names_file());
    describe(*cmd, "  binnacle study single-course                          # the single-course method's study\n");
    describe(*sc,
             "  binnacle study single-course                          # print the study\n"
             "  binnacle study single-course --update docs/single-course.md\n");
    return [o]() {
        const std::string md = single_course_study_markdown(o->study);
        if (o->update.empty()) {
            write_output(o->output, md);
            return exit_ok;
        }
        std::string doc = read_input(o->update);
        const auto b = doc.find(begin_mark), e = doc.find(end_mark);
        if (b == std::string::npos || e == std::string::npos || e < b)
            throw InputError(fmt::format("no {} … {} section to update", begin_mark, end_mark), o->update);
        const std::size_t from = b + std::string(begin_mark).size();
        doc = doc.substr(0, from) + "\n" + md + doc.substr(e);
        write_output(o->update, doc);
        return exit_ok;
    };
}

}  // namespace binnacle::cli
