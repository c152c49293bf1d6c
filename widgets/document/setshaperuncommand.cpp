// SPDX-License-Identifier: GPL-3.0-or-later
#include "setshaperuncommand.h"

#include <utility>

namespace loco {

SetShapeRunCommand::SetShapeRunCommand(StudioDocument *document, std::optional<ShapeRun> after, Describe describe)
    : DescribedCommand(std::move(describe)), m_document(document), m_before(document->shapeRun()),
      m_after(std::move(after))
{
}

void SetShapeRunCommand::undo()
{
    m_document->setShapeRun(m_before);
}

void SetShapeRunCommand::redo()
{
    m_document->setShapeRun(m_after);
}

} // namespace loco
