#pragma once
// spoonbot.samples/1: the samples of one or more curves, the same columns in CSV and JSON.
// CSV: "curve,phase,t_s,q1_deg..q5_deg,v1_deg_s..,a1_deg_s2..,j1_deg_s3..", one row per
// curve and instant. JSON: schema, units, columns and per curve its head, metrics
// (spoonbot.metrics/1's) and samples as rows in the columns' order, one per line.

#include "common/error.h"
#include "compare/comparisoncurve.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <vector>

namespace spoonbot {

QByteArray samplesToCsv(const std::vector<ComparisonCurve> &curves);
//! `context` adds top-level keys that say what was planned (a cycle's preset, mode, hold_at_s).
QByteArray samplesToJson(const std::vector<ComparisonCurve> &curves, const QJsonObject &context = {});

//! samplesToCsv() / samplesToJson() written atomically; DiskFull or Io, old file kept, on failure.
VoidResult saveSamplesCsv(const std::vector<ComparisonCurve> &curves, const QString &path);
VoidResult saveSamplesJson(const std::vector<ComparisonCurve> &curves, const QString &path);

} // namespace spoonbot
