<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>FitnessAxes</name>
    <message numerus="yes">
        <source>Sum of %1 over %n scenarios</source>
        <translation>
            <numerusform>Sum of %1 over %n scenarios</numerusform>
            <numerusform>Sum of %1 over %n scenarios</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Mean of %1 over %n scenarios</source>
        <translation>
            <numerusform>Mean of %1 over %n scenarios</numerusform>
            <numerusform>Mean of %1 over %n scenarios</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Worst %1 of %n scenarios</source>
        <translation>
            <numerusform>Worst %1 of %n scenarios</numerusform>
            <numerusform>Worst %1 of %n scenarios</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>RepeatSeries</name>
    <message numerus="yes">
        <source>final best over %n run(s): median %1, quartiles %2 – %3; best %4 (seed %5)</source>
        <translation>
            <numerusform>final best over %n run: median %1, quartiles %2 – %3; best %4 (seed %5)</numerusform>
            <numerusform>final best over %n runs: median %1, quartiles %2 – %3; best %4 (seed %5)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>RunStatusText</name>
    <message numerus="yes">
        <source>%1 of %n true evaluation(s)</source>
        <translation>
            <numerusform>%1 of %n true evaluation</numerusform>
            <numerusform>%1 of %n true evaluations</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>best fitness %1 after %n iteration(s) (true evaluations: %2)</source>
        <translation>
            <numerusform>best fitness %1 after %n iteration (true evaluations: %2)</numerusform>
            <numerusform>best fitness %1 after %n iterations (true evaluations: %2)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>loco::ClipExportDialog</name>
    <message numerus="yes">
        <source>Saved %n frame(s) to %1.</source>
        <translation>
            <numerusform>Saved %n frame to %1.</numerusform>
            <numerusform>Saved %n frames to %1.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>loco::EditorMessages</name>
    <message numerus="yes">
        <source>… and %n more (in the tooltip)</source>
        <translation>
            <numerusform>… and %n more (in the tooltip)</numerusform>
            <numerusform>… and %n more (in the tooltip)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>loco::GaitLibraryDialog</name>
    <message numerus="yes">
        <source>Build a gait library for %1 (%n gait(s))</source>
        <translation>
            <numerusform>Build a gait library for %1 (%n gait)</numerusform>
            <numerusform>Build a gait library for %1 (%n gaits)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Done: %n gait(s) in the library, stored in the project.</source>
        <translation>
            <numerusform>Done: %n gait in the library, stored in the project.</numerusform>
            <numerusform>Done: %n gaits in the library, stored in the project.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Keep a partial gait library (%n gait(s))</source>
        <translation>
            <numerusform>Keep a partial gait library (%n gait)</numerusform>
            <numerusform>Keep a partial gait library (%n gaits)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Cancelled. %n finished gait(s) kept in the project; Build resumes from them.</source>
        <translation>
            <numerusform>Cancelled. %n finished gait kept in the project; Build resumes from them.</numerusform>
            <numerusform>Cancelled. %n finished gaits kept in the project; Build resumes from them.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>loco::GaitTableModel</name>
    <message numerus="yes">
        <source>Over the %n scenario(s) it was trained on (%1).</source>
        <translation>
            <numerusform>Over the %n scenario it was trained on (%1).</numerusform>
            <numerusform>Over the %n scenarios it was trained on (%1).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Over the %n scenario(s) of the failure map it was last evaluated on.</source>
        <translation>
            <numerusform>Over the %n scenario of the failure map it was last evaluated on.</numerusform>
            <numerusform>Over the %n scenarios of the failure map it was last evaluated on.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Recorded fitness: %1, the %2 over its %n training scenario(s).</source>
        <translation>
            <numerusform>Recorded fitness: %1, the %2 over its %n training scenario.</numerusform>
            <numerusform>Recorded fitness: %1, the %2 over its %n training scenarios.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Over the %n physics drawn from the ranges: mean Δx %1 m, worst %2 m (fitness mean %3, worst %4).</source>
        <translation>
            <numerusform>Over the %n physics drawn from the ranges: mean Δx %1 m, worst %2 m (fitness mean %3, worst %4).</numerusform>
            <numerusform>Over the %n physics drawn from the ranges: mean Δx %1 m, worst %2 m (fitness mean %3, worst %4).</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>loco::HardwarePanel</name>
    <message numerus="yes">
        <source>Pushing “%1” (%n byte(s)) to %2…</source>
        <translation>
            <numerusform>Pushing “%1” (%n byte) to %2…</numerusform>
            <numerusform>Pushing “%1” (%n bytes) to %2…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Pushing the gait library (%n gait(s)) to %1…</source>
        <translation>
            <numerusform>Pushing the gait library (%n gait) to %1…</numerusform>
            <numerusform>Pushing the gait library (%n gaits) to %1…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>gait library (%n gait(s))</source>
        <translation>
            <numerusform>gait library (%n gait)</numerusform>
            <numerusform>gait library (%n gaits)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Pushed the gait library (%n gait(s)) to %1; it switches by its own diagnosis.</source>
        <translation>
            <numerusform>Pushed the gait library (%n gait) to %1; it switches by its own diagnosis.</numerusform>
            <numerusform>Pushed the gait library (%n gaits) to %1; it switches by its own diagnosis.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>loco::HistoryFile</name>
    <message numerus="yes">
        <source>expected %n value(s), found %1</source>
        <translation>
            <numerusform>expected %n value, found %1</numerusform>
            <numerusform>expected %n values, found %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>loco::MainWindow</name>
    <message numerus="yes">
        <source>The optimizer will train on %n scenario(s).</source>
        <translation>
            <numerusform>The optimizer will train on %n scenario.</numerusform>
            <numerusform>The optimizer will train on %n scenarios.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>loco::OptimizationForm</name>
    <message numerus="yes">
        <source>Training on %n scenario(s) from the failure panel: %1</source>
        <translation>
            <numerusform>Training on %n scenario from the failure panel: %1</numerusform>
            <numerusform>Training on %n scenarios from the failure panel: %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>loco::OptimizerPanel</name>
    <message numerus="yes">
        <source>%1 — %n module(s)</source>
        <translation>
            <numerusform>%1 — %n module</numerusform>
            <numerusform>%1 — %n modules</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Done: %n run(s)</source>
        <translation>
            <numerusform>Done: %n run</numerusform>
            <numerusform>Done: %n runs</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Stopped after %n run(s)</source>
        <translation>
            <numerusform>Stopped after %n run</numerusform>
            <numerusform>Stopped after %n runs</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>loco::OrganismEditor</name>
    <message numerus="yes">
        <source>Valid robot: %n module(s) in %1×%2 cells.</source>
        <translation>
            <numerusform>Valid robot: %n module in %1×%2 cells.</numerusform>
            <numerusform>Valid robot: %n modules in %1×%2 cells.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>… and %n more</source>
        <translation>
            <numerusform>… and %n more</numerusform>
            <numerusform>… and %n more</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Cannot place a module: an organism has at most %n module(s).</source>
        <translation>
            <numerusform>Cannot place a module: an organism has at most %n module.</numerusform>
            <numerusform>Cannot place a module: an organism has at most %n modules.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>loco::PhysicsRangesRow</name>
    <message numerus="yes">
        <source>Every candidate runs under %n physics drawn from these ranges around the values above; its fitness is their mean or worst:
%1</source>
        <translation>
            <numerusform>Every candidate runs under %n physics drawn from these ranges around the values above; its fitness is their mean or worst:
%1</numerusform>
            <numerusform>Every candidate runs under %n physics drawn from these ranges around the values above; its fitness is their mean or worst:
%1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>loco::ShapeGallery</name>
    <message numerus="yes">
        <source>%n module(s); budget %1, %2 true evaluations</source>
        <translation>
            <numerusform>%n module; budget %1, %2 true evaluations</numerusform>
            <numerusform>%n modules; budget %1, %2 true evaluations</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>loco::SuggestShapesDialog</name>
    <message numerus="yes">
        <source>%n shape(s) scored, %1 true evaluations; best so far %2, Δx %3 m</source>
        <translation>
            <numerusform>%n shape scored, %1 true evaluations; best so far %2, Δx %3 m</numerusform>
            <numerusform>%n shapes scored, %1 true evaluations; best so far %2, Δx %3 m</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Suggest shapes (%n shape(s))</source>
        <translation>
            <numerusform>Suggest shapes (%n shape)</numerusform>
            <numerusform>Suggest shapes (%n shapes)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Done: %n shape(s) scored, stored in the project. Double-click one to open it.</source>
        <translation>
            <numerusform>Done: %n shape scored, stored in the project. Double-click it to open it.</numerusform>
            <numerusform>Done: %n shapes scored, stored in the project. Double-click one to open it.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Keep a cancelled shape search (%n shape(s))</source>
        <translation>
            <numerusform>Keep a cancelled shape search (%n shape)</numerusform>
            <numerusform>Keep a cancelled shape search (%n shapes)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Cancelled. %n scored shape(s) kept in the project; Continue goes on from them.</source>
        <translation>
            <numerusform>Cancelled. %n scored shape kept in the project; Continue goes on from it.</numerusform>
            <numerusform>Cancelled. %n scored shapes kept in the project; Continue goes on from them.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Start from my shape: the robot has %n module(s), the search&apos;s shapes %1.</source>
        <translation>
            <numerusform>Start from my shape: the robot has %n module, the search&apos;s shapes %1.</numerusform>
            <numerusform>Start from my shape: the robot has %n modules, the search&apos;s shapes %1.</numerusform>
        </translation>
    </message>
</context>
</TS>
