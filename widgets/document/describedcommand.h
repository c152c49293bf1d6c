// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QUndoCommand>

#include <functional>

namespace loco {

// An undo command that can name itself again: its text comes from a
// function calling tr(), so after a language switch the studio calls
// retranslate() on every command on the stack and the Undo menu speaks the
// new language (editor/setcellscommand.h says its own texts the same way).
class DescribedCommand : public QUndoCommand
{
public:
    using Describe = std::function<QString()>;

    explicit DescribedCommand(Describe describe) : m_describe(std::move(describe)) { retranslate(); }
    Q_DISABLE_COPY_MOVE(DescribedCommand)

    virtual void retranslate()
    {
        if (m_describe)
            setText(m_describe());
    }

protected:
    DescribedCommand() = default; // for commands that say their text themselves

private:
    Describe m_describe;
};

} // namespace loco
