#include "violationreport.h"

#include "command.h"

#include <QTextStream>

namespace spoonbot::cli {

void addStrictOption(QCommandLineParser &parser)
{
    parser.addOption({QStringLiteral("strict"),
                      QStringLiteral("Exit with code 3 when the plan breaks a joint limit (the output is printed all the same).")});
}

int reportViolations(const QCommandLineParser &parser, const std::vector<ComparisonCurve> &curves, Format format)
{
    int count = 0;
    QTextStream err(stderr);
    for (const ComparisonCurve &curve : curves) {
        for (const LimitViolation &violation : curve.metrics.violations) {
            ++count;
            if (format != Format::Text)
                err << "spoonbot-cli: violation: " << curve.label << ": " << QString::fromStdString(violation.toString()) << '\n';
        }
    }
    err.flush();
    if (count > 0 && parser.isSet(QStringLiteral("strict"))) {
        err << "spoonbot-cli: --strict: " << count << (count == 1 ? " violation" : " violations") << Qt::endl;
        return kExitViolation;
    }
    return kExitOk;
}

} // namespace spoonbot::cli
