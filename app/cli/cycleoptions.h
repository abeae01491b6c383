#pragma once
// The options that select a feeding cycle: a poses file and overrides of its parameters.

#include "common/error.h"
#include "cycle/feedingcycle.h"
#include "cycle/posesfile.h"

#include <QCommandLineParser>

namespace spoonbot::cli {

//! Adds --<fileOption> FILE, --bowl, --preset and --mode (the caller adds --profile, which
//! overrides the file's profile when given).
void addCycleOptions(QCommandLineParser &parser, const QString &fileOption);

//! The poses file named by --<fileOption>, with the options' overrides applied.
Result<PosesFile> posesFromOptions(const QCommandLineParser &parser, const QString &fileOption);

} // namespace spoonbot::cli
