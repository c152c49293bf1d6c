// SPDX-License-Identifier: GPL-3.0-or-later
#include "setlibrarycommand.h"

#include <utility>

namespace loco {

SetLibraryCommand::SetLibraryCommand(StudioDocument *document, std::optional<GaitLibrary> after, Describe describe)
    : DescribedCommand(std::move(describe)), m_document(document), m_before(document->library()), m_after(std::move(after))
{
}

void SetLibraryCommand::undo()
{
    m_document->setLibrary(m_before);
}

void SetLibraryCommand::redo()
{
    m_document->setLibrary(m_after);
}

} // namespace loco
