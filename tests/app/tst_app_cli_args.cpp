// The command line's one parser (app/cli_args.h): flags, options with a value (separate or,
// where allowed, inline), positionals in order, and the first problem with where it stood.
#include <QtTest>

#include "app/cli_args.h"

using hil::app::CliArgs;
using hil::app::CliError;
using hil::app::CliSpec;
using hil::app::parse_cli;

class TestCliArgs : public QObject {
    Q_OBJECT
    const CliSpec spec_{{"--realtime"}, {"--csv", "--set"}, true};

  private slots:
    void items_come_in_command_line_order() {
        const CliArgs a = parse_cli(
            {"cfg.json", "--set", "a=1", "--realtime", "--csv=out.csv", "--set=b=2"}, spec_);
        QVERIFY(!a.error);
        QCOMPARE(a.items.size(), std::size_t{5});
        QVERIFY(a.items[0].is_positional());
        QCOMPARE(a.items[0].value, QString("cfg.json"));
        QCOMPARE(a.items[1].name, QString("--set"));
        QCOMPARE(a.items[1].value, QString("a=1"));
        QCOMPARE(a.items[1].index, 1);
        QCOMPARE(a.items[1].value_index, 2);
        QCOMPARE(a.items[2].name, QString("--realtime"));
        QCOMPARE(a.items[3].name, QString("--csv"));
        QCOMPARE(a.items[3].value, QString("out.csv"));
        QCOMPARE(a.items[4].value, QString("b=2"));  // split at the first '=' only
    }

    void a_value_is_the_next_argument_whatever_it_looks_like() {
        const CliArgs a = parse_cli({"--set", "--realtime", "--csv", ""}, spec_);
        QVERIFY(!a.error);
        QCOMPARE(a.items.size(), std::size_t{2});
        QCOMPARE(a.items[0].value, QString("--realtime"));
        QCOMPARE(a.items[1].value, QString());  // empty: the command says what it expected
    }

    void the_first_problem_ends_the_items() {
        CliArgs a = parse_cli({"x.json", "--frobnicate", "--set", "a=1"}, spec_);
        QVERIFY(a.error);
        QCOMPARE(a.error->kind, CliError::UnknownOption);
        QCOMPARE(a.error->arg, QString("--frobnicate"));
        QCOMPARE(a.error->index, 1);
        QCOMPARE(a.items.size(), std::size_t{1});

        a = parse_cli({"--realtime", "--csv"}, spec_);
        QVERIFY(a.error);
        QCOMPARE(a.error->kind, CliError::MissingValue);
        QCOMPARE(a.error->arg, QString("--csv"));
        QCOMPARE(a.error->index, 1);
    }

    void inline_values_only_where_allowed_and_only_for_options_with_a_value() {
        CliArgs a = parse_cli({"--realtime=1"}, spec_);
        QVERIFY(a.error);
        QCOMPARE(a.error->arg, QString("--realtime=1"));  // a flag takes no value
        a = parse_cli({"--nope=1"}, spec_);
        QVERIFY(a.error);
        QCOMPARE(a.error->arg, QString("--nope=1"));
        a = parse_cli({"--csv=out.csv"}, CliSpec{{}, {"--csv"}, false});
        QVERIFY(a.error);
        QCOMPARE(a.error->kind, CliError::UnknownOption);
        a = parse_cli({"-"}, spec_);
        QVERIFY(a.error);  // anything starting with '-' that is not declared
    }
};

QTEST_GUILESS_MAIN(TestCliArgs)
#include "tst_app_cli_args.moc"
