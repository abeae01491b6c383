#pragma once
// A QTest main() that also takes `--cases N` (seeded random property tests) and
// `--seed S` before handing the remaining arguments to QTest.

#include <QtTest/QTest>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace spoonbot::test {

//! Number of random cases per property test [count]; set by --cases.
inline int &propertyCases()
{
    static int cases = 200;
    return cases;
}

//! Seed of the random property tests; set by --seed so a failure can be replayed.
inline std::uint32_t &propertySeed()
{
    static std::uint32_t seed = 20261213u;
    return seed;
}

inline std::vector<char *> takeOwnArguments(int argc, char **argv)
{
    std::vector<char *> rest;
    for (int i = 0; i < argc; ++i) {
        if (i + 1 < argc && std::strcmp(argv[i], "--cases") == 0) {
            propertyCases() = std::atoi(argv[++i]);
        } else if (i + 1 < argc && std::strcmp(argv[i], "--seed") == 0) {
            propertySeed() = static_cast<std::uint32_t>(std::strtoul(argv[++i], nullptr, 10));
        } else {
            rest.push_back(argv[i]);
        }
    }
    return rest;
}

} // namespace spoonbot::test

//! Like QTEST_GUILESS_MAIN / QTEST_MAIN, plus --cases and --seed.
#define SPOONBOT_TEST_MAIN_IMPL(AppClass, TestClass)                                     \
    int main(int argc, char **argv)                                                      \
    {                                                                                    \
        auto rest = spoonbot::test::takeOwnArguments(argc, argv);                        \
        int restCount = static_cast<int>(rest.size());                                   \
        AppClass app(restCount, rest.data());                                            \
        TestClass tc;                                                                    \
        QTEST_SET_MAIN_SOURCE_PATH                                                       \
        return QTest::qExec(&tc, restCount, rest.data());                                \
    }

#define SPOONBOT_TEST_MAIN_CORE(TestClass) SPOONBOT_TEST_MAIN_IMPL(QCoreApplication, TestClass)
#define SPOONBOT_TEST_MAIN_GUI(TestClass) SPOONBOT_TEST_MAIN_IMPL(QApplication, TestClass)
