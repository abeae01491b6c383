#pragma once
// The names and units of spoonbot's export schema, documented in docs/export-schema.md.
// Versioned: a reader that knows spoonbot.samples/1 can read every file that says so.

#include <QByteArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QStringList>

namespace spoonbot {

inline constexpr const char *kSamplesSchema = "spoonbot.samples/1"; //!< joint samples of curves
inline constexpr const char *kMetricsSchema = "spoonbot.metrics/1"; //!< peaks and values at 0, T/2, T

//! "t_s", "q1_deg" … "q5_deg", "v1_deg_s" …, "a1_deg_s2" …, "j1_deg_s3" …: one sample.
QStringList sampleColumns();
//! {"t": "s", "q": "deg", "v": "deg/s", "a": "deg/s^2", "j": "deg/s^3"}
QJsonObject sampleUnits();
//! The units of the metrics' keys, by their suffix ("deg_s": "deg/s", "mm_s": "mm/s" …).
QJsonObject metricsUnits();

//! A number for CSV: the shortest text that reads back as the same double; empty when it is
//! not finite (an unbounded peak).
QByteArray csvNumber(double value);
//! A CSV field: quoted when it holds a comma, a quote or a line break.
QByteArray csvText(const QString &text);
//! A number for JSON: null when it is not finite (JSON has no infinity).
QJsonValue jsonNumber(double value);

} // namespace spoonbot
