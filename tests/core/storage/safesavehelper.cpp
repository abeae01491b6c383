// The helper process of tst_safesaves: saves with one saver of savers.h under conditions a
// test may not impose on itself (a file-size limit, another user, a SIGKILL at any moment).
//   safesavehelper <saver> <dir> full-disk   files limited to 1 KiB, SIGXFSZ ignored; saves variant 1
//   safesavehelper <saver> <dir> read-only   as the user 'nobody' when root; saves variant 1
//   safesavehelper <saver> <dir> loop        prints "ready", then saves the variant not on disk,
//                                            the other, ... until killed: every save changes the file
// Exit status: 0 saved, 1 a save failed (its error on stdout), 2 bad arguments, 3 setup failed.

#include "savers.h"

#include <QFile>

#include <csignal>
#include <cstdio>
#include <cstring>

#include <grp.h>
#include <pwd.h>
#include <sys/resource.h>
#include <unistd.h>

using namespace spoonbot;

namespace {

constexpr rlim_t kFileSizeLimitBytes = 1024; //!< [bytes] the "full disk"

bool limitFileSize()
{
    std::signal(SIGXFSZ, SIG_IGN); // a write past the limit then fails with EFBIG
    const rlimit limit{kFileSizeLimitBytes, kFileSizeLimitBytes};
    return setrlimit(RLIMIT_FSIZE, &limit) == 0;
}

//! Root writes into read-only directories: drop to 'nobody', for whom 0555 holds.
bool becomeUnprivileged()
{
    if (geteuid() != 0)
        return true;
    const passwd *nobody = getpwnam("nobody");
    return nobody && setgroups(0, nullptr) == 0 && setgid(nobody->pw_gid) == 0 && setuid(nobody->pw_uid) == 0
           && geteuid() != 0;
}

int saveOnce(const test::Saver &saver, const QString &dir, int variant)
{
    const VoidResult s = saver.save(dir, variant);
    if (s)
        return 0;
    std::printf("%s\n", s.error().toString().c_str());
    return 1;
}

} // namespace

int main(int argc, char **argv)
{
    const test::Saver *saver = argc == 4 ? test::saverNamed(QString::fromLocal8Bit(argv[1])) : nullptr;
    if (!saver)
        return 2;
    const QString dir = QString::fromLocal8Bit(argv[2]);
    const char *mode = argv[3];
    if (std::strcmp(mode, "full-disk") == 0)
        return limitFileSize() ? saveOnce(*saver, dir, 1) : 3;
    if (std::strcmp(mode, "read-only") == 0)
        return becomeUnprivileged() ? saveOnce(*saver, dir, 1) : 3;
    if (std::strcmp(mode, "loop") != 0)
        return 2;
    std::printf("ready\n");
    std::fflush(stdout);
    QFile onDisk(test::in(dir, saver->fileName));
    const bool zeroOnDisk = onDisk.open(QIODevice::ReadOnly) && onDisk.readAll() == saver->bytes(0);
    for (int variant = zeroOnDisk ? 1 : 0;; variant = 1 - variant) {
        if (const int failed = saveOnce(*saver, dir, variant))
            return failed;
    }
}
