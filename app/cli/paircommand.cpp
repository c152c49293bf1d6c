// SPDX-License-Identifier: GPL-3.0-or-later
#include "paircommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "linkcommand.h"

#include "hardware/pairingstore.h"

#include <QTextStream>

#include <cstdio>

namespace loco::cli {

int runPair(const QStringList &arguments)
{
    const QString verb = QStringLiteral("pair");
    // `loco pair URL` reads as the other verbs' `--to URL`.
    QStringList args = arguments;
    if (args.size() >= 2 && !args[1].startsWith(QLatin1Char('-')))
        args.insert(1, QStringLiteral("--to"));
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Pair with a robot: check its pairing code (printed by the robot when its key was made) with a signed\n"
        "auth-check, then store the key for the robot's id, owner-only, where loco and the studio find it."));
    LinkCommand::addOptions(parser, 5);
    parser.addOption({QStringLiteral("code"), QStringLiteral("The pairing code (else read from stdin)."),
                      QStringLiteral("CODE")});
    if (auto stop = parseVerbArguments(parser, args, verb))
        return *stop;
    if (!parser.positionalArguments().isEmpty()) {
        printUsageError(verb, QStringLiteral("usage: loco pair URL [--code CODE]"));
        return BadInput;
    }
    QString code = parser.value(QStringLiteral("code"));
    if (!parser.isSet(QStringLiteral("code"))) {
        std::fputs("pairing code: ", stderr);
        code = QTextStream(stdin).readLine();
    }
    const auto key = LinkKey::fromText(code);
    if (!key) {
        printUsageError(verb, QStringLiteral("the pairing code must be 64 hex digits (groups of 4 may be separated "
                                             "by '-'), as loco-robotd printed it"));
        return BadInput;
    }
    LinkCommand link(verb, parser);
    if (!link.readOptions())
        return BadInput;
    link.client().setKey(*key);
    QObject::connect(&link.client(), &RobotClient::commandAcked, [&](MessageType type) {
        if (type != MessageType::AuthCheck)
            return;
        const PairingStore store;
        if (auto stored = store.setKey(link.client().hello().robotId, *key); !stored) {
            link.fail(QString::fromStdString(stored.error().toString()), RuntimeFailure);
            return;
        }
        std::printf("paired with %s (%s); key stored in %s\n", link.client().hello().robotId.c_str(),
                    qPrintable(link.client().peerName()), qPrintable(store.path()));
        link.finish(Success);
    });
    QObject::connect(&link.client(), &RobotClient::commandNacked,
                     [&](MessageType type, NackReason reason, const QString &message) {
                         if (type != MessageType::AuthCheck)
                             return;
                         // The robot checked the code and it does not hold: say that, not how.
                         if (reason == NackReason::BadSignature)
                             link.fail(QStringLiteral("wrong code: %1 did not accept this pairing code; enter the "
                                                      "code the robot printed when its key was made (nothing stored)")
                                           .arg(link.client().peerName()),
                                       BadInput);
                         else
                             link.fail(QStringLiteral("%1 refused the pairing code: %2")
                                           .arg(link.client().peerName(), message),
                                       BadInput);
                     });
    return link.run([&] {
        if (!link.client().hello().signaturesRequired) {
            link.fail(QStringLiteral("%1 is unpaired (started with --no-key): there is nothing to pair with")
                          .arg(link.client().peerName()),
                      BadInput);
            return;
        }
        link.client().checkPairing();
    });
}

} // namespace loco::cli
