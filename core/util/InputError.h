#pragma once
// The one exception type for bad input: a file that cannot be read, parsed or validated, or a
// command-line value out of range. what() reads "FILE: problem" so that the CLI can print it as
// is and exit with status 2. Code that reads files throws it; nothing else should.
#include <QString>
#include <stdexcept>

namespace arbib {

class InputError : public std::runtime_error {
public:
    InputError(const QString& source, const QString& problem)
        : std::runtime_error(
              (source.isEmpty() ? problem : source + QStringLiteral(": ") + problem).toStdString()),
          source_(source),
          problem_(problem) {}
    /// File name (or other origin, e.g. "--steps") the problem was found in.
    const QString& source() const { return source_; }
    /// What is wrong, naming the key or line.
    const QString& problem() const { return problem_; }
    QString message() const { return QString::fromStdString(what()); }

private:
    QString source_;
    QString problem_;
};

}  // namespace arbib
