// binnacle: the command-line tool. Exit 0 success, 1 failure, 2 bad input (one line on stderr naming the
// input, line, field and reason).
#include <exception>
#include <iostream>

#include "binnacle/error.hpp"
#include "binnacle/version.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
    using namespace binnacle::cli;
    CLI::App app{"binnacle -- ship magnetic compass deviation: swing analysis, deviation table, the single-course method, the compass record"};
    app.set_version_flag("--version", std::string("binnacle ") + binnacle::version_string);
    app.require_subcommand(1);
    describe(app,
             "  binnacle analyze examples/swing.csv            # coefficients A..E, λ and the table\n"
             "  binnacle table --coefficients 0.3,-4.2,2.9,1.1,-0.2 --step 10\n"
             "  binnacle convert --coefficients 0.3,-4.2,2.9,1.1,-0.2 --magnetic 090 --variation 3W\n"
             "  binnacle simulate --ship examples/ship.json --step 45 -o swing.csv\n"
             "  binnacle actualize --course 045 --deviation 2.9E --hk-ratio 0.951 --lambda 0.922 \\\n"
             "      --coefficients 0.29,1.02,-1.13,1.28,0.35         # B and C restored on one course\n"
             "  binnacle vessel add --name Example --imo 9074729      # the compass record: vessel, compass,\n"
             "  binnacle status --vessel 9074729                      #   swing record, actualize, status\n"
             "Run 'binnacle COMMAND --help' for each command. Exit status: 0 ok, 1 failure, 2 bad input.");
    Runner sim = add_simulate(app), ana = add_analyze(app), tab = add_table(app), con = add_convert(app),
           act = add_actualize(app), acc = add_accuracy(app), stu = add_study(app), ves = add_vessel(app),
           cmp = add_compass_cmd(app), swi = add_swing(app), his = add_history(app), exp = add_export(app),
           imp = add_import(app), sta = add_status(app), fld = add_field(app),
           sun = add_sun(app), obs = add_observe(app), lat = add_latitude(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        // One line, like every other bad input.
        std::cerr << "binnacle: " << e.what() << " (see binnacle --help)\n";
        return exit_bad_input;
    }
    try {
        for (auto* sub : app.get_subcommands()) {
            const std::string& name = sub->get_name();
            if (name == "simulate") return sim();
            if (name == "analyze") return ana();
            if (name == "table") return tab();
            if (name == "convert") return con();
            if (name == "actualize") return act();
            if (name == "accuracy") return acc();
            if (name == "study") return stu();
            if (name == "vessel") return ves();
            if (name == "compass") return cmp();
            if (name == "swing") return swi();
            if (name == "history") return his();
            if (name == "export") return exp();
            if (name == "import") return imp();
            if (name == "status") return sta();
            if (name == "field") return fld();
            if (name == "observe") return obs();
            if (name == "latitude") return lat();
            if (name == "sun") return sun();
        }
        return exit_failure;
    } catch (const binnacle::InputError& e) {
        std::cerr << "binnacle: " << e.what() << '\n';
        return exit_bad_input;
    } catch (const binnacle::DomainError& e) {
        std::cerr << "binnacle: " << e.what() << '\n';
        return exit_bad_input;
    } catch (const std::exception& e) {
        std::cerr << "binnacle: " << e.what() << '\n';
        return exit_failure;
    }
}
