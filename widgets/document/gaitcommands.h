// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "describedcommand.h"
#include "studiodocument.h"

#include <optional>

namespace loco {

// The user's edits of the gait list as undo steps: a gait added (an edited
// copy, an opened file), one deleted, one renamed, an optimization run's
// result. Each stores the gait and where it stood, so undo puts the list and
// the current gait back exactly.

class AddGaitCommand final : public DescribedCommand
{
public:
    // Appends `gait` and makes it current.
    AddGaitCommand(StudioDocument *document, NamedGait gait, Describe describe);
    Q_DISABLE_COPY_MOVE(AddGaitCommand)

    void undo() override;
    void redo() override;
    int index() const { return m_index; }

private:
    StudioDocument *m_document; // owns the undo stack, so it outlives every command
    NamedGait m_gait;
    int m_index;
    int m_currentBefore;
};

class RemoveGaitCommand final : public DescribedCommand
{
public:
    RemoveGaitCommand(StudioDocument *document, int index, Describe describe);
    Q_DISABLE_COPY_MOVE(RemoveGaitCommand)

    void undo() override;
    void redo() override;

private:
    StudioDocument *m_document;
    NamedGait m_gait;
    int m_index;
    int m_currentBefore;
};

class RenameGaitCommand final : public DescribedCommand
{
public:
    RenameGaitCommand(StudioDocument *document, int index, QString name, Describe describe);
    Q_DISABLE_COPY_MOVE(RenameGaitCommand)

    void undo() override;
    void redo() override;

private:
    StudioDocument *m_document;
    int m_index;
    QString m_before;
    QString m_after;
};

// A finished optimization run: its best gait (appended and made current)
// and its progress record, as one step. Undo takes both out of the project;
// the Progress dock keeps drawing the run until another document is opened,
// as a record of what ran in this session.
class AddRunCommand final : public DescribedCommand
{
public:
    AddRunCommand(StudioDocument *document, std::optional<NamedGait> gait, std::optional<RunRecord> run,
                  Describe describe);
    Q_DISABLE_COPY_MOVE(AddRunCommand)

    void undo() override;
    void redo() override;
    // Where the gait lands, -1 without one.
    int gaitIndex() const { return m_gait ? m_gaitIndex : -1; }

private:
    StudioDocument *m_document;
    std::optional<NamedGait> m_gait;
    std::optional<RunRecord> m_run;
    int m_gaitIndex;
    int m_runIndex;
    int m_currentBefore;
};

} // namespace loco
