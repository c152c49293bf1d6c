// SPDX-License-Identifier: GPL-3.0-or-later
// The user's pairing keys: written by QSettings, read back through the
// bounded reader, whatever the file turns out to be.
#include "boundedfile.h"
#include "hardware/pairingstore.h"

#include "../support/fifowriter.h"

#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace loco;

namespace {

TEST(PairingStore, KeysComeBackByRobotId)
{
    QTemporaryDir dir;
    const PairingStore store(dir.filePath(QStringLiteral("LocoStudio/robot-keys.ini")));
    const LinkKey first = LinkKey::generate(), second = LinkKey::generate();
    ASSERT_TRUE(store.setKey("loco-robotd", first));
    ASSERT_TRUE(store.setKey("robot/2 ü=[x]", second)); // free text: ids are stored as hex
    EXPECT_EQ(store.key("loco-robotd"), first);
    EXPECT_EQ(store.key("robot/2 ü=[x]"), second);
    EXPECT_FALSE(store.key("another robot"));
    const LinkKey replaced = LinkKey::generate();
    ASSERT_TRUE(store.setKey("loco-robotd", replaced));
    EXPECT_EQ(store.key("loco-robotd"), replaced);
    EXPECT_EQ(QFile(store.path()).permissions() & (QFileDevice::ReadGroup | QFileDevice::ReadOther), 0);
}

TEST(PairingStore, AStoreThatCannotBeReadHoldsNoKeys)
{
    QTemporaryDir dir;
    const QString written = dir.filePath(QStringLiteral("written.ini"));
    const LinkKey key = LinkKey::generate();
    ASSERT_TRUE(PairingStore(written).setKey("loco-robotd", key));
    QFile file(written);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QByteArray bytes = file.readAll();

    // A FIFO is read as the file it stands for.
    const QString fifo = dir.filePath(QStringLiteral("fifo.ini"));
    testsupport::FifoWriter writer(fifo, bytes);
    ASSERT_TRUE(writer.made());
    EXPECT_EQ(PairingStore(fifo).key("loco-robotd"), key);

    EXPECT_FALSE(PairingStore(dir.path()).key("loco-robotd")); // a folder
    EXPECT_FALSE(PairingStore(dir.filePath(QStringLiteral("missing.ini"))).key("loco-robotd"));
    const QString huge = dir.filePath(QStringLiteral("huge.ini"));
    QFile big(huge);
    ASSERT_TRUE(big.open(QIODevice::WriteOnly));
    ASSERT_TRUE(big.write(bytes) == bytes.size() && big.resize(files::kPairingStore.limit + 1));
    big.close();
    EXPECT_FALSE(PairingStore(huge).key("loco-robotd")); // over the limit: not read
    // Storing where a folder is fails, naming the file.
    const auto stored = PairingStore(dir.path()).setKey("loco-robotd", key);
    ASSERT_FALSE(stored);
    EXPECT_EQ(stored.error().file, dir.path().toStdString());
}

} // namespace
