#pragma once
// The entry point of every subcommand (one file each: cmd_<name>.cpp).

#include "command.h"

#include <QStringList>

namespace spoonbot::cli {

int runFk(const QStringList &arguments);
int runIk(const QStringList &arguments);
int runPlan(const QStringList &arguments);
int runCoeffs(const QStringList &arguments);
int runCompare(const QStringList &arguments);
int runPorts(const QStringList &arguments);
int runRun(const QStringList &arguments);
int runCycle(const QStringList &arguments);
int runVia(const QStringList &arguments);
int runFlash(const QStringList &arguments);

} // namespace spoonbot::cli
