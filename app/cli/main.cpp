// arbib: the headless command line of ARBIB Workbench.
#include <QCoreApplication>
#include <QLocale>

#include "cli/CliSupport.h"
#include "cli/Commands.h"

namespace {
constexpr const char* kUsage =
    "usage: arbib <command> [options]\n"
    "\n"
    "commands:\n"
    "  run        run a network on the simulated Khepera, write trace and spike logs\n"
    "  classify   name the behaviour in a trace (wall-following, circling, ...)\n"
    "  evolve     evolve networks with the paper's genetic programming (batch, resumable)\n"
    "\n"
    "'arbib <command> --help' describes a command's options.\n";
}

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("arbib"));
    QCoreApplication::setApplicationVersion(QStringLiteral(ARBIB_VERSION));
    QLocale::setDefault(QLocale::c());
    QStringList args = QCoreApplication::arguments();
    args.removeFirst();
    if (args.isEmpty() || args.first() == QLatin1String("--help") || args.first() == QLatin1String("-h")) {
        std::fputs(kUsage, args.isEmpty() ? stderr : stdout);
        return args.isEmpty() ? arbib::cli::kExitBadInput : arbib::cli::kExitOk;
    }
    if (args.first() == QLatin1String("--version")) {
        arbib::cli::out(QStringLiteral("arbib " ARBIB_VERSION));
        return 0;
    }
    const QString command = args.takeFirst();
    using namespace arbib::cli;
    if (command == QLatin1String("run")) return runCommand(args);
    if (command == QLatin1String("classify")) return classifyCommand(args);
    if (command == QLatin1String("evolve")) return evolveCommand(args);
    err(QStringLiteral("arbib: unknown command '%1'").arg(command));
    std::fputs(kUsage, stderr);
    return kExitBadInput;
}
