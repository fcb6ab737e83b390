#pragma once
// Tests that need something a machine may lack (a program, a package, root). Outside CI such a
// test skips and says what to install; under CI (CI=true, where .ci/run has installed
// everything and runs as root) a missing requirement fails, so a skipped test is never counted
// as a passed one there.
#include <QByteArray>
#include <QtTest>

namespace arbib::testsupport {

/// True under CI (the environment variable CI is "true").
inline bool underCi() {
    return qEnvironmentVariable("CI") == QLatin1String("true");
}

}  // namespace arbib::testsupport

/// Ends the current test function because `what` is missing; `remedy` says how to get it (the
/// Debian package). A failure under CI, a skip elsewhere.
#define ARBIB_REQUIREMENT_MISSING(what, remedy)                                             \
    do {                                                                                    \
        const QByteArray arbibMissing = QByteArray(what) + " (" + QByteArray(remedy) + ")"; \
        if (arbib::testsupport::underCi())                                                  \
            QFAIL(("CI=true and " + arbibMissing).constData());                             \
        QSKIP(arbibMissing.constData());                                                    \
    } while (false)
