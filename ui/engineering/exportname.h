#pragma once
// What the export dialog proposes and what it writes: "<profiles>-<date>.<suffix>", and the
// chosen type's suffix added to a name typed without it.

#include "compare/comparisoncurve.h"

#include <QDate>
#include <QString>

#include <vector>

namespace spoonbot {

//! "septic-2026-12-18.csv"; several curves joined by '+' ("cubic+septic-…"); characters
//! that are awkward in file names (spaces, parentheses, '/') become '-'.
QString proposedExportName(const std::vector<ComparisonCurve> &curves, const QString &suffix, const QDate &date);
//! `path` with ".suffix" appended unless it already ends so (in any case).
QString withSuffix(const QString &path, const QString &suffix);

} // namespace spoonbot
