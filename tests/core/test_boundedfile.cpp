// SPDX-License-Identifier: GPL-3.0-or-later
// The one reader of every file the programs take: regular files, FIFOs and
// devices are read up to the kind's limit; directories, files over it and
// missing ones are refused, naming the file and what was expected.
#include "boundedfile.h"

#include "../support/fifowriter.h"

#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <unistd.h>

namespace loco {
namespace {

constexpr FileKind kSmall{"a test file", "test files", 64 * files::kKiB};

QByteArray pattern(qsizetype size)
{
    QByteArray bytes(size, Qt::Uninitialized);
    for (qsizetype i = 0; i < size; ++i)
        bytes[i] = static_cast<char>('a' + i % 26);
    return bytes;
}

void writeFile(const QString &path, const QByteArray &bytes)
{
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    ASSERT_EQ(file.write(bytes), bytes.size());
}

TEST(BoundedFile, ReadsARegularFileUpToItsLimit)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("at-limit.txt"));
    const QByteArray bytes = pattern(kSmall.limit);
    writeFile(path, bytes);
    const auto read = readBoundedFile(path, kSmall);
    ASSERT_TRUE(read) << read.error().toString();
    EXPECT_EQ(*read, bytes);

    writeFile(dir.filePath(QStringLiteral("empty.txt")), {});
    const auto empty = readBoundedFile(dir.filePath(QStringLiteral("empty.txt")), kSmall);
    ASSERT_TRUE(empty);
    EXPECT_TRUE(empty->isEmpty());
}

TEST(BoundedFile, RefusesAFileOverTheLimitByItsSize)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("huge.json"));
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    ASSERT_TRUE(file.resize(files::kGait.limit + 1)); // sparse: nothing of it is ever read
    file.close();
    const auto read = readBoundedFile(path, files::kGait);
    ASSERT_FALSE(read);
    EXPECT_EQ(read.error().toString(), path.toStdString() + ": file is larger than the 16 MiB limit for gait files");
    EXPECT_EQ(checkBoundedFile(path, files::kGait).error().message, read.error().message);
}

TEST(BoundedFile, RefusesMissingFilesAndDirectories)
{
    QTemporaryDir dir;
    const QString missing = dir.filePath(QStringLiteral("absent.grid"));
    EXPECT_EQ(readBoundedFile(missing, files::kRobot).error().toString(),
              missing.toStdString() + ": cannot open: no such file");
    EXPECT_EQ(readBoundedFile(dir.path(), files::kRobot).error().toString(),
              dir.path().toStdString() + ": cannot open: is a directory, expected a .grid file");
    EXPECT_EQ(checkBoundedFile(missing, files::kRobot).error().message, "cannot open: no such file");
    EXPECT_EQ(checkBoundedFile(dir.path(), files::kRobot).error().message,
              "cannot open: is a directory, expected a .grid file");
    if (::geteuid() != 0) { // permissions do not stop root
        const QString locked = dir.filePath(QStringLiteral("locked.grid"));
        writeFile(locked, "x");
        QFile::setPermissions(locked, QFileDevice::WriteOwner);
        EXPECT_EQ(readBoundedFile(locked, files::kRobot).error().message, "cannot open: Permission denied");
    }
}

// More than a pipe holds at once, so the reader must loop to the end.
TEST(BoundedFile, ReadsAFifoToItsEnd)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("scenarios.json"));
    const QByteArray bytes = pattern(600 * files::kKiB);
    testsupport::FifoWriter writer(path, bytes);
    ASSERT_TRUE(writer.made());
    // Checking does not open it: the writer still waits for its reader.
    EXPECT_TRUE(checkBoundedFile(path, files::kScenarios));
    EXPECT_FALSE(writer.opened());
    const auto read = readBoundedFile(path, files::kScenarios);
    ASSERT_TRUE(read) << read.error().toString();
    EXPECT_EQ(*read, bytes);
}

TEST(BoundedFile, AnEndlessStreamIsRefusedOnceItPassesTheLimit)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("endless"));
    testsupport::FifoWriter writer(path, pattern(4096), true);
    ASSERT_TRUE(writer.made());
    const auto read = readBoundedFile(path, kSmall);
    ASSERT_FALSE(read);
    EXPECT_EQ(read.error().message, "file is larger than the 64 KiB limit for test files");
    EXPECT_GT(writer.written(), kSmall.limit);

    const auto zero = readBoundedFile(QStringLiteral("/dev/zero"), kSmall);
    ASSERT_FALSE(zero);
    EXPECT_EQ(zero.error().toString(), "/dev/zero: file is larger than the 64 KiB limit for test files");
    const auto null = readBoundedFile(QStringLiteral("/dev/null"), kSmall);
    ASSERT_TRUE(null);
    EXPECT_TRUE(null->isEmpty());
}

TEST(BoundedFile, LimitsAreNamedAsPeopleReadThem)
{
    EXPECT_EQ(fileLimitText(files::kRobot.limit), "1024 KiB"); // as robot files always said
    EXPECT_EQ(fileLimitText(files::kGait.limit), "16 MiB");
    EXPECT_EQ(fileLimitText(files::kLinkKey.limit), "64 KiB");
    EXPECT_EQ(fileLimitText(1000), "1000 bytes");
}

} // namespace
} // namespace loco
