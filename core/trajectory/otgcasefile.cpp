#include "trajectory/otgcasefile.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace spoonbot {

namespace {

//! Column blocks after `case,kind`, each kJointCount wide, in file order.
enum Block { VMax, AMax, JMax, Q0, V0, A0, Qf, Vf, Af, kBlocks };
constexpr int kColumns = 2 + kBlocks * kJointCount + 1;

std::vector<std::string> splitCsv(const std::string &line)
{
    std::vector<std::string> cells;
    std::stringstream in(line);
    std::string cell;
    while (std::getline(in, cell, ','))
        cells.push_back(cell);
    if (!line.empty() && line.back() == ',')
        cells.emplace_back();
    return cells;
}

Result<OtgCase> parseRow(const std::vector<std::string> &cells, const std::vector<std::string> &header, int lineNo)
{
    const std::string where = "line " + std::to_string(lineNo);
    if (static_cast<int>(cells.size()) != kColumns)
        return Error{ErrorCode::InvalidArgument, where + ": " + std::to_string(cells.size()) + " columns; the format has "
                                                     + std::to_string(kColumns)};
    double v[kColumns] = {};
    for (int c = 2; c < kColumns; ++c) {
        const std::string &text = cells[static_cast<std::size_t>(c)];
        char *end = nullptr;
        v[c] = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0')
            return Error{ErrorCode::InvalidArgument, where + ": column " + header[static_cast<std::size_t>(c)] + " is '" + text
                                                         + "'; must be a number"};
    }
    OtgCase out;
    out.id = cells[0];
    out.kind = cells[1];
    const auto at = [&](Block b, int joint) { return v[2 + b * kJointCount + joint]; };
    for (int j = 0; j < kJointCount; ++j) {
        OtgJointInput &in = out.input.joints[static_cast<std::size_t>(j)];
        in.limits = JerkLimits{at(VMax, j), at(AMax, j), at(JMax, j)};
        in.start = JerkState{at(Q0, j), at(V0, j), at(A0, j)};
        in.goalDeg = at(Qf, j);
        in.goalVelocityDegS = at(Vf, j);
        out.goalAccelDegS2[j] = at(Af, j);
    }
    out.referenceDurationS = v[kColumns - 1];
    return out;
}

} // namespace

Result<std::vector<OtgCase>> readOtgCases(const std::string &path)
{
    std::ifstream file(path);
    if (!file)
        return Error{ErrorCode::Io, "cannot open cases file '" + path + "'"};
    std::vector<OtgCase> cases;
    std::vector<std::string> header;
    std::string line;
    for (int lineNo = 1; std::getline(file, line); ++lineNo) {
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (line.empty() || line[0] == '#')
            continue;
        std::vector<std::string> cells = splitCsv(line);
        if (header.empty()) {
            if (static_cast<int>(cells.size()) != kColumns || cells[0] != "case")
                return Error{ErrorCode::InvalidArgument, "line " + std::to_string(lineNo) + ": expected the header 'case,kind,vmax1,...,duration_s' ("
                                                             + std::to_string(kColumns) + " columns)"};
            header = std::move(cells);
            continue;
        }
        Result<OtgCase> row = parseRow(cells, header, lineNo);
        if (!row)
            return row.error();
        cases.push_back(std::move(row).value());
    }
    if (header.empty())
        return Error{ErrorCode::InvalidArgument, "cases file '" + path + "' has no header line"};
    return cases;
}

} // namespace spoonbot
