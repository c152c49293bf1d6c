<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="cs_CZ">
<context>
    <name>FitnessAxes</name>
    <message>
        <source>True evaluations · solid: best, dashed: mean</source>
        <translation>Skutečná vyhodnocení · plná: nejlepší, čárkovaná: průměr</translation>
    </message>
    <message>
        <source>Fitness</source>
        <translation>Fitness</translation>
    </message>
    <message>
        <source>Eq. 4.1</source>
        <translation>rov. 4.1</translation>
    </message>
    <message>
        <source>Eq. 4.1 backwards</source>
        <translation>rov. 4.1 pozpátku</translation>
    </message>
    <message>
        <source>the turning fitness (left)</source>
        <translation>fitness otáčení (vlevo)</translation>
    </message>
    <message>
        <source>the turning fitness (right)</source>
        <translation>fitness otáčení (vpravo)</translation>
    </message>
    <message>
        <source>Fitness (what it measures was not recorded)</source>
        <translation>Fitness (co měří, nebylo zaznamenáno)</translation>
    </message>
    <message>
        <source>Fitness: %1</source>
        <translation>Fitness: %1</translation>
    </message>
    <message>
        <source>Sum of %1 over the scenarios of %2</source>
        <translation>Součet %1 přes scénáře %2</translation>
    </message>
    <message>
        <source>Mean of %1 over the scenarios of %2</source>
        <translation>Průměr %1 přes scénáře %2</translation>
    </message>
    <message>
        <source>Worst %1 of the scenarios of %2</source>
        <translation>Minimum %1 přes scénáře %2</translation>
    </message>
    <message>
        <source>Sum of %1 over 1 scenario</source>
        <translation>Součet %1 přes 1 scénář</translation>
    </message>
    <message numerus="yes">
        <source>Sum of %1 over %n scenarios</source>
        <translation>
            <numerusform>Součet %1 přes %n scénář</numerusform>
            <numerusform>Součet %1 přes %n scénáře</numerusform>
            <numerusform>Součet %1 přes %n scénářů</numerusform>
        </translation>
    </message>
    <message>
        <source>Mean of %1 over 1 scenario</source>
        <translation>Průměr %1 přes 1 scénář</translation>
    </message>
    <message numerus="yes">
        <source>Mean of %1 over %n scenarios</source>
        <translation>
            <numerusform>Průměr %1 přes %n scénář</numerusform>
            <numerusform>Průměr %1 přes %n scénáře</numerusform>
            <numerusform>Průměr %1 přes %n scénářů</numerusform>
        </translation>
    </message>
    <message>
        <source>Worst %1 of 1 scenario</source>
        <translation>Minimum %1 přes 1 scénář</translation>
    </message>
    <message numerus="yes">
        <source>Worst %1 of %n scenarios</source>
        <translation>
            <numerusform>Minimum %1 přes %n scénář</numerusform>
            <numerusform>Minimum %1 přes %n scénáře</numerusform>
            <numerusform>Minimum %1 přes %n scénářů</numerusform>
        </translation>
    </message>
    <message>
        <source>read from a file that does not say</source>
        <translation>načteno ze souboru, který to neuvádí</translation>
    </message>
    <message>
        <source>%1 · a = %2, b = %3 · %4 s</source>
        <translation>%1 · a = %2, b = %3 · %4 s</translation>
    </message>
    <message>
        <source>%1 · %2</source>
        <translation>%1 · %2</translation>
    </message>
</context>
<context>
    <name>MethodCoefficients</name>
    <message>
        <source>applies to pso, fe-pso, ga, fe-ga and cmaes</source>
        <translation>platí pro pso, fe-pso, ga, fe-ga a cmaes</translation>
    </message>
    <message>
        <source>must be a whole number %1..10000 for %2</source>
        <translation>musí být celé číslo %1..10000 pro %2</translation>
    </message>
    <message>
        <source>applies to pso and fe-pso only</source>
        <translation>platí jen pro pso a fe-pso</translation>
    </message>
    <message>
        <source>must be in [%1, %2]</source>
        <translation>musí být v [%1, %2]</translation>
    </message>
    <message>
        <source>applies to ga and fe-ga only</source>
        <translation>platí jen pro ga a fe-ga</translation>
    </message>
    <message>
        <source>must be in [0, 1]</source>
        <translation>musí být v [0, 1]</translation>
    </message>
    <message>
        <source>must be in (0, 1)</source>
        <translation>musí být v (0, 1)</translation>
    </message>
    <message>
        <source>population × keep fraction must keep at least 3 and replace at least 1 (keeps %1 of %2)</source>
        <translation>populace × ponechaný podíl musí ponechat aspoň 3 a nahradit aspoň 1 (ponechá %1 z %2)</translation>
    </message>
    <message>
        <source>applies to cmaes only</source>
        <translation>platí jen pro cmaes</translation>
    </message>
    <message>
        <source>must be in (0, 1] (a fraction of each parameter&apos;s range)</source>
        <translation>musí být v (0, 1] (podíl rozsahu každého parametru)</translation>
    </message>
    <message>
        <source>must be a whole number</source>
        <translation>musí být celé číslo</translation>
    </message>
    <message>
        <source>must be a number</source>
        <translation>musí být číslo</translation>
    </message>
</context>
<context>
    <name>OptimizationRequest</name>
    <message>
        <source>must be pso, fe-pso, ga, fe-ga, cmaes or hybrid, not &quot;%1&quot;</source>
        <translation>musí být pso, fe-pso, ga, fe-ga, cmaes nebo hybrid, ne „%1“</translation>
    </message>
    <message>
        <source>must be in (0, 600] s</source>
        <translation>musí být v (0, 600] s</translation>
    </message>
    <message>
        <source>must be a whole number 0..1000000</source>
        <translation>musí být celé číslo 0..1000000</translation>
    </message>
    <message>
        <source>must be a whole number 0..1000000000</source>
        <translation>musí být celé číslo 0..1000000000</translation>
    </message>
    <message>
        <source>must be in [0, 100000]</source>
        <translation>musí být v [0, 100000]</translation>
    </message>
    <message>
        <source>give a budget: iterations, true evaluations or minutes</source>
        <translation>zadejte rozpočet: iterace, skutečná vyhodnocení nebo minuty</translation>
    </message>
    <message>
        <source>must be 0 (all cores) .. 256</source>
        <translation>musí být 0 (všechna jádra) .. 256</translation>
    </message>
    <message>
        <source>a and b must be in [0, 1000]</source>
        <translation>a i b musí být v [0, 1000]</translation>
    </message>
    <message>
        <source>must be in [0, 1]</source>
        <translation>musí být v [0, 1]</translation>
    </message>
    <message>
        <source>must be in (0, 1]</source>
        <translation>musí být v (0, 1]</translation>
    </message>
    <message>
        <source>The list of training scenarios is empty.</source>
        <translation>Seznam trénovacích scénářů je prázdný.</translation>
    </message>
    <message>
        <source>Failure training &quot;%1&quot;: %2</source>
        <translation>Trénování s poruchami „%1“: %2</translation>
    </message>
    <message>
        <source>must be %1</source>
        <translation>musí být %1</translation>
    </message>
    <message>
        <source>must be forward, backward, rotate-left or rotate-right</source>
        <translation>musí být forward, backward, rotate-left nebo rotate-right</translation>
    </message>
    <message>
        <source>must be {&quot;a&quot;: A, &quot;b&quot;: B} with numbers</source>
        <translation>musí být {&quot;a&quot;: A, &quot;b&quot;: B} s čísly</translation>
    </message>
    <message>
        <source>must be an object of physics settings</source>
        <translation>musí být objekt s nastavením fyziky</translation>
    </message>
    <message>
        <source>is not a physics setting</source>
        <translation>není nastavení fyziky</translation>
    </message>
    <message>
        <source>must be a number</source>
        <translation>musí být číslo</translation>
    </message>
    <message>
        <source>must be a non-negative integer</source>
        <translation>musí být nezáporné celé číslo</translation>
    </message>
    <message>
        <source>must be sum, mean or min</source>
        <translation>musí být sum, mean nebo min</translation>
    </message>
    <message>
        <source>must be a list of scenario strings</source>
        <translation>musí být seznam řetězců se scénáři</translation>
    </message>
    <message>
        <source>has a bad entry &quot;%1&quot;</source>
        <translation>má chybnou položku „%1“</translation>
    </message>
    <message>
        <source>must be [a, b]</source>
        <translation>musí být [a, b]</translation>
    </message>
    <message>
        <source>has a bad entry &quot;%1&quot;: %2</source>
        <translation>má chybnou položku „%1“: %2</translation>
    </message>
    <message>
        <source>structured applies to cmaes only; use random with %1</source>
        <translation>structured platí jen pro cmaes; s %1 použijte random</translation>
    </message>
    <message>
        <source>must be random or structured</source>
        <translation>musí být random nebo structured</translation>
    </message>
    <message>
        <source>mirror applies to the sine CPG only</source>
        <translation>mirror platí jen pro sinusový CPG</translation>
    </message>
    <message>
        <source>robot &quot;%1&quot; has no modules that mirror each other across its long axis</source>
        <translation>robot „%1“ nemá moduly, které by se zrcadlily podél jeho podélné osy</translation>
    </message>
    <message>
        <source>must be none or mirror</source>
        <translation>musí být none nebo mirror</translation>
    </message>
    <message>
        <source>Training scenario &quot;%1&quot; names module %2, but the robot has %3 modules.</source>
        <translation>Trénovací scénář „%1“ uvádí modul %2, ale robot má %3 modulů.</translation>
    </message>
</context>
<context>
    <name>RepeatSeries</name>
    <message>
        <source>no run finished an iteration</source>
        <translation>žádný běh nedokončil iteraci</translation>
    </message>
    <message numerus="yes">
        <source>final best over %n run(s): median %1, quartiles %2 – %3; best %4 (seed %5)</source>
        <translation>
            <numerusform>nejlepší konečná fitness z %n běhu: medián %1, kvartily %2 – %3; nejlepší %4 (semínko %5)</numerusform>
            <numerusform>nejlepší konečná fitness z %n běhů: medián %1, kvartily %2 – %3; nejlepší %4 (semínko %5)</numerusform>
            <numerusform>nejlepší konečná fitness z %n běhů: medián %1, kvartily %2 – %3; nejlepší %4 (semínko %5)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>RobotDescriptions</name>
    <message>
        <source>Five modules in a plus sign: a pitching row of three along x with one pitching arm on each side (thesis 4.2.6).</source>
        <translation>Pět modulů do kříže: klopící řada tří modulů podél osy x a po jednom klopícím rameni na každé straně (diplomová práce, 4.2.6).</translation>
    </message>
    <message>
        <source>A six-module yawing spine along x with four short pitching legs.</source>
        <translation>Zatáčející páteř ze šesti modulů podél osy x se čtyřmi krátkými klopícími nohami.</translation>
    </message>
    <message>
        <source>Sixteen modules: a four-module spine along x with four three-module legs (thesis Fig. 2.1).</source>
        <translation>Šestnáct modulů: páteř ze čtyř modulů podél osy x a čtyři nohy po třech modulech (diplomová práce, obr. 2.1).</translation>
    </message>
    <message>
        <source>Five modules in an S: two rows of two along x joined by one cross-pitching module (thesis 4.2.6).</source>
        <translation>Pět modulů do tvaru S: dvě dvojice podél osy x spojené jedním modulem, který klopí napříč (diplomová práce, 4.2.6).</translation>
    </message>
    <message>
        <source>Three modules in a row, every hinge pitching in the x-z plane (thesis 4.2.6).</source>
        <translation>Tři moduly v řadě, všechny klouby klopí v rovině x-z (diplomová práce, 4.2.6).</translation>
    </message>
    <message>
        <source>Four modules in a row, every hinge pitching in the x-z plane (thesis 4.2.6).</source>
        <translation>Čtyři moduly v řadě, všechny klouby klopí v rovině x-z (diplomová práce, 4.2.6).</translation>
    </message>
    <message>
        <source>Five modules in a row, every hinge pitching in the x-z plane (thesis 4.2.6).</source>
        <translation>Pět modulů v řadě, všechny klouby klopí v rovině x-z (diplomová práce, 4.2.6).</translation>
    </message>
</context>
<context>
    <name>RunStatusText</name>
    <message>
        <source>&lt; 1 s</source>
        <translation>&lt; 1 s</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <source>%1 h %2 min</source>
        <translation>%1 h %2 min</translation>
    </message>
    <message>
        <source>Iteration %1 of %2</source>
        <translation>Iterace %1 z %2</translation>
    </message>
    <message>
        <source> · %1 left</source>
        <translation> · zbývá %1</translation>
    </message>
    <message>
        <source>Run %1 of %2 · %3</source>
        <translation>Běh %1 z %2 · %3</translation>
    </message>
    <message>
        <source>“%1” updated</source>
        <translation>aktualizováno „%1“</translation>
    </message>
    <message>
        <source>added as “%1”</source>
        <translation>přidáno jako „%1“</translation>
    </message>
    <message>
        <source>Finished: %1; %2.</source>
        <translation>Dokončeno: %1; %2.</translation>
    </message>
    <message>
        <source>Stopped: %1; %2. Continue goes on from here.</source>
        <translation>Zastaveno: %1; %2. Tlačítkem Navázat pokračujete odsud.</translation>
    </message>
    <message>
        <source>Stopped: %1; %2.</source>
        <translation>Zastaveno: %1; %2.</translation>
    </message>
    <message>
        <source>the best run&apos;s gait was updated</source>
        <translation>chůze nejlepšího běhu byla aktualizována</translation>
    </message>
    <message>
        <source>the best run&apos;s gait was added</source>
        <translation>chůze nejlepšího běhu byla přidána</translation>
    </message>
    <message>
        <source>Finished %1: %2; %3.</source>
        <translation>Dokončeno %1: %2; %3.</translation>
    </message>
    <message>
        <source>Stopped %1: %2; %3. Continue goes on from here.</source>
        <translation>Zastaveno %1: %2; %3. Tlačítkem Navázat pokračujete odsud.</translation>
    </message>
    <message>
        <source>Stopped %1: %2; %3.</source>
        <translation>Zastaveno %1: %2; %3.</translation>
    </message>
    <message numerus="yes">
        <source>%1 of %n true evaluation(s)</source>
        <translation>
            <numerusform>%1 z %n skutečného vyhodnocení</numerusform>
            <numerusform>%1 z %n skutečných vyhodnocení</numerusform>
            <numerusform>%1 z %n skutečných vyhodnocení</numerusform>
        </translation>
    </message>
    <message>
        <source>Best %1 · mean %2 · evaluations: %3 true, %4 estimated · %5</source>
        <translation>Nejlepší %1 · průměr %2 · vyhodnocení: skutečná %3, odhadnutá %4 · %5</translation>
    </message>
    <message numerus="yes">
        <source>best fitness %1 after %n iteration(s) (true evaluations: %2)</source>
        <translation>
            <numerusform>nejlepší fitness %1 po %n iteraci (skutečná vyhodnocení: %2)</numerusform>
            <numerusform>nejlepší fitness %1 po %n iteracích (skutečná vyhodnocení: %2)</numerusform>
            <numerusform>nejlepší fitness %1 po %n iteracích (skutečná vyhodnocení: %2)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ShapeDocument</name>
    <message>
        <source>Suggested by a shape search (seed %1): Δx %2 m</source>
        <translation>Navrženo hledáním tvarů (semínko %1): Δx %2 m</translation>
    </message>
    <message>
        <source>, %1 m with %2</source>
        <translation>, %1 m při %2</translation>
    </message>
    <message>
        <source>%1 gait</source>
        <translation>Chůze %1</translation>
    </message>
</context>
<context>
    <name>loco::CalibrateDialog</name>
    <message>
        <source>Calibrate the simulator</source>
        <translation>Kalibrace simulátoru</translation>
    </message>
    <message>
        <source>The robot makes a minute of test motions: each module steps and sweeps, then the whole body crawls. The simulator&apos;s physics are then fitted to what it measured and set in the project (Edit ▸ Undo takes them back). Give it room to move.</source>
        <translation>Robot asi minutu zkouší pohyby: každý modul skočí a projede kmitočty, pak se plazí celé tělo. Fyzika simulátoru se pak přizpůsobí tomu, co robot naměřil, a nastaví se v projektu (Úpravy ▸ Zpět ji vrátí). Nechte mu místo k pohybu.</translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation>&amp;Spustit</translation>
    </message>
    <message>
        <source>Connect to a robot first (Hardware dock).</source>
        <translation>Nejprve se připojte k robotu (panel Hardware).</translation>
    </message>
    <message>
        <source>The robot is another organism than the project&apos;s.</source>
        <translation>Robot je jiný organismus než ten v projektu.</translation>
    </message>
    <message>
        <source>Probing the robot…</source>
        <translation>Zkušební pohyby robotu…</translation>
    </message>
    <message>
        <source>the project has no robot</source>
        <translation>projekt nemá robota</translation>
    </message>
    <message>
        <source>Fitting the physics to %1 recorded probes…</source>
        <translation>Přizpůsobuji fyziku %1 zaznamenaným zkouškám…</translation>
    </message>
    <message>
        <source>Calibrated: joint error %1 → %2 rad.</source>
        <translation>Kalibrováno: chyba kloubů %1 → %2 rad.</translation>
    </message>
    <message>
        <source>Calibration failed: %1</source>
        <translation>Kalibrace selhala: %1</translation>
    </message>
    <message>
        <source>Measure the crawls with the tracker at %1 (fits the floor&apos;s friction too)</source>
        <translation>Změřit plazení sledovačem na %1 (napasuje i tření podlahy)</translation>
    </message>
    <message>
        <source>The tracker %1: %2</source>
        <translation>Sledovač %1: %2</translation>
    </message>
</context>
<context>
    <name>loco::ClipExportDialog</name>
    <message>
        <source>Export Clip</source>
        <translation>Exportovat klip</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Procházet…</translation>
    </message>
    <message>
        <source>Animated GIF (.gif)</source>
        <translation>Animovaný GIF (.gif)</translation>
    </message>
    <message>
        <source>MP4 video, H.264 (.mp4)</source>
        <translation>Video MP4, H.264 (.mp4)</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>×</source>
        <translation>×</translation>
    </message>
    <message>
        <source>Camera follows the robot</source>
        <translation>Kamera sleduje robota</translation>
    </message>
    <message>
        <source>&amp;File:</source>
        <translation>&amp;Soubor:</translation>
    </message>
    <message>
        <source>F&amp;ormat:</source>
        <translation>F&amp;ormát:</translation>
    </message>
    <message>
        <source>&amp;Length:</source>
        <translation>&amp;Délka:</translation>
    </message>
    <message>
        <source>Frames per &amp;second:</source>
        <translation>Snímků za se&amp;kundu:</translation>
    </message>
    <message>
        <source>Si&amp;ze:</source>
        <translation>&amp;Velikost:</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Exportovat</translation>
    </message>
    <message>
        <source>ffmpeg not found: install Debian&apos;s ffmpeg to export clips.</source>
        <translation>ffmpeg nebyl nalezen: pro export klipů nainstalujte balíček ffmpeg z Debianu.</translation>
    </message>
    <message>
        <source>Animated GIF (*.gif)</source>
        <translation>Animovaný GIF (*.gif)</translation>
    </message>
    <message>
        <source>MP4 video (*.mp4)</source>
        <translation>Video MP4 (*.mp4)</translation>
    </message>
    <message>
        <source>The file name must end in .gif or .mp4.</source>
        <translation>Název souboru musí končit na .gif nebo .mp4.</translation>
    </message>
    <message>
        <source>Rendering…</source>
        <translation>Vykreslování…</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>Rušení…</translation>
    </message>
    <message>
        <source>Encoding with ffmpeg…</source>
        <translation>Kódování pomocí ffmpeg…</translation>
    </message>
    <message>
        <source>Rendering frame %1 of %2…</source>
        <translation>Vykreslování snímku %1 z %2…</translation>
    </message>
    <message numerus="yes">
        <source>Saved %n frame(s) to %1.</source>
        <translation>
            <numerusform>Uložen %n snímek do %1.</numerusform>
            <numerusform>Uloženy %n snímky do %1.</numerusform>
            <numerusform>Uloženo %n snímků do %1.</numerusform>
        </translation>
    </message>
    <message>
        <source>Cancelled: no file was written or changed.</source>
        <translation>Zrušeno: žádný soubor nebyl zapsán ani změněn.</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Zrušit</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Zavřít</translation>
    </message>
</context>
<context>
    <name>loco::ClipExportJob</name>
    <message>
        <source>The export is already running.</source>
        <translation>Export již probíhá.</translation>
    </message>
    <message>
        <source>The gait does not fit this robot.</source>
        <translation>Chůze neodpovídá tomuto robotovi.</translation>
    </message>
    <message>
        <source>The simulation settings are invalid (time step).</source>
        <translation>Nastavení simulace je neplatné (časový krok).</translation>
    </message>
    <message>
        <source>The clip needs 0 &lt; seconds &lt;= 600, 0 &lt; frames per second &lt;= 240 and a size of 16..4096 pixels each way.</source>
        <translation>Klip vyžaduje 0 &lt; sekundy &lt;= 600, 0 &lt; snímky za sekundu &lt;= 240 a velikost 16..4096 pixelů v každém směru.</translation>
    </message>
    <message>
        <source>The file name must end in .gif or .mp4.</source>
        <translation>Název souboru musí končit na .gif nebo .mp4.</translation>
    </message>
    <message>
        <source>ffmpeg not found: install Debian&apos;s ffmpeg to export clips.</source>
        <translation>ffmpeg nebyl nalezen: pro export klipů nainstalujte balíček ffmpeg z Debianu.</translation>
    </message>
    <message>
        <source>Cannot export the clip: %1</source>
        <translation>Klip nelze exportovat: %1</translation>
    </message>
    <message>
        <source>Cannot draw the clip: %1</source>
        <translation>Klip nelze vykreslit: %1</translation>
    </message>
</context>
<context>
    <name>loco::DocumentExports</name>
    <message>
        <source>The robot is not valid yet.</source>
        <translation>Robot zatím není platný.</translation>
    </message>
    <message>
        <source>The current gait was made for another robot.</source>
        <translation>Aktuální chůze byla vytvořena pro jiného robota.</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>Exportováno: %1</translation>
    </message>
    <message>
        <source>Export robot as URDF</source>
        <translation>Exportovat robota jako URDF</translation>
    </message>
    <message>
        <source>URDF robots (*.urdf);;All files (*)</source>
        <translation>Roboti URDF (*.urdf);;Všechny soubory (*)</translation>
    </message>
    <message>
        <source>Export gait as firmware C</source>
        <translation>Exportovat chůzi jako firmware v C</translation>
    </message>
    <message>
        <source>C sources (*.c);;All files (*)</source>
        <translation>Zdrojové soubory C (*.c);;Všechny soubory (*)</translation>
    </message>
    <message>
        <source>Export gait file</source>
        <translation>Exportovat soubor chůze</translation>
    </message>
    <message>
        <source>Gaits (*.json);;All files (*)</source>
        <translation>Chůze (*.json);;Všechny soubory (*)</translation>
    </message>
    <message>
        <source>Export robot as MJCF</source>
        <translation>Exportovat robota jako MJCF</translation>
    </message>
    <message>
        <source>MuJoCo models (*.xml);;All files (*)</source>
        <translation>Modely MuJoCo (*.xml);;Všechny soubory (*)</translation>
    </message>
</context>
<context>
    <name>loco::DocumentFiles</name>
    <message>
        <source>Cannot open project</source>
        <translation>Projekt nelze otevřít</translation>
    </message>
    <message>
        <source>%1 cannot be opened. The open project is unchanged.</source>
        <translation>%1 nelze otevřít. Otevřený projekt zůstává beze změny.</translation>
    </message>
    <message>
        <source>Cannot open robot</source>
        <translation>Robota nelze otevřít</translation>
    </message>
    <message>
        <source>%1 is not a valid robot file. The current robot is unchanged.</source>
        <translation>%1 není platný soubor robota. Aktuální robot zůstává beze změny.</translation>
    </message>
    <message>
        <source>Open as Draft</source>
        <translation>Otevřít jako koncept</translation>
    </message>
    <message>
        <source>Cannot open gait</source>
        <translation>Chůzi nelze otevřít</translation>
    </message>
    <message>
        <source>%1 was made for another robot; it is kept but cannot play.</source>
        <translation>%1 byla vytvořena pro jiného robota; zůstává v projektu, ale nelze ji přehrát.</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Otevřít</translation>
    </message>
    <message>
        <source>Robots, projects and gaits (*.grid *.locoproj *.json);;Robot files (*.grid);;Projects (*.locoproj);;Gaits (*.json);;All files (*)</source>
        <translation>Roboti, projekty a chůze (*.grid *.locoproj *.json);;Soubory robotů (*.grid);;Projekty (*.locoproj);;Chůze (*.json);;Všechny soubory (*)</translation>
    </message>
    <message>
        <source>Cannot save</source>
        <translation>Nelze uložit</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Uloženo: %1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Saved %1 as a draft: it is not a valid robot yet</source>
        <translation>%1 uloženo jako koncept: zatím nejde o platného robota</translation>
    </message>
    <message>
        <source>Saved the robot to %1. Gaits and runs are kept only in a project: save the project too.</source>
        <translation>Robot uložen do %1. Chůze a běhy se uchovávají pouze v projektu: uložte také projekt.</translation>
    </message>
    <message>
        <source>untitled</source>
        <translation>bez názvu</translation>
    </message>
    <message>
        <source>Projects (*.locoproj)</source>
        <translation>Projekty (*.locoproj)</translation>
    </message>
    <message>
        <source>Robot files (*.grid)</source>
        <translation>Soubory robotů (*.grid)</translation>
    </message>
    <message>
        <source>Save As</source>
        <translation>Uložit jako</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Neuložené změny</translation>
    </message>
    <message>
        <source>The project has unsaved changes. Save them first?</source>
        <translation>Projekt obsahuje neuložené změny. Chcete je nejprve uložit?</translation>
    </message>
    <message>
        <source>Recover unsaved work</source>
        <translation>Obnovit neuloženou práci</translation>
    </message>
    <message>
        <source>%1 is an older gait: its recorded fitness counts metres, not module lengths.</source>
        <translation>%1 je starší chůze: její zaznamenaná fitness počítá metry, ne délky modulů.</translation>
    </message>
    <message>
        <source>Open gait %1</source>
        <translation>Otevřít chůzi %1</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Bez názvu</translation>
    </message>
    <message>
        <source>never saved</source>
        <translation>nikdy neuloženo</translation>
    </message>
    <message>
        <source>A LocoStudio window did not close normally. Restore its unsaved work on “%1” (%2), last written %3?</source>
        <translation>Okno LocoStudia nebylo řádně ukončeno. Obnovit jeho neuloženou práci na „%1“ (%2), naposledy zapsanou %3?</translation>
    </message>
</context>
<context>
    <name>loco::EditorMessages</name>
    <message>
        <source>Left click: place · right click: erase · drag: paint · R: rotate · Shift+R: pitch/yaw · 1–8: brush, 0: eraser · Ctrl+click: failure · Ctrl+wheel: zoom</source>
        <translation>Levé tlačítko: umístit · pravé tlačítko: smazat · tažení: kreslit · R: otočit · Shift+R: klopení/zatáčení · 1–8: štětec, 0: guma · Ctrl+klik: porucha · Ctrl+kolečko: přiblížení</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more (in the tooltip)</source>
        <translation>
            <numerusform>… a %n další (celé v bublinové nápovědě)</numerusform>
            <numerusform>… a %n další (celé v bublinové nápovědě)</numerusform>
            <numerusform>… a %n dalších (celé v bublinové nápovědě)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>loco::FailureMapPlot</name>
    <message>
        <source>Gait: %1</source>
        <translation>Chůze: %1</translation>
    </message>
    <message>
        <source>Fitness: %1 module lengths</source>
        <translation>Fitness: %1 délek modulu</translation>
    </message>
    <message>
        <source>%1 % of the healthy robot&apos;s</source>
        <translation>%1 % fitness zdravého robota</translation>
    </message>
    <message>
        <source>The worst case of this gait.</source>
        <translation>Nejhorší případ této chůze.</translation>
    </message>
    <message>
        <source>Click to play it in the 3D view.</source>
        <translation>Kliknutím ji přehrajete ve 3D pohledu.</translation>
    </message>
    <message>
        <source>healthy</source>
        <translation>zdravý</translation>
    </message>
    <message>
        <source>No module failed</source>
        <translation>Žádný modul neselhal</translation>
    </message>
    <message>
        <source>module %1 stuck at %2 rad</source>
        <translation>modul %1 zaseknutý na %2 rad</translation>
    </message>
    <message>
        <source>module %1 limp</source>
        <translation>modul %1 bez síly</translation>
    </message>
    <message>
        <source>module %1 weak (%2 % torque)</source>
        <translation>modul %1 slabý (%2 % momentu)</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Selhání: %1</translation>
    </message>
    <message>
        <source>fitness (Eq. 4.1, module lengths)</source>
        <translation>fitness (rov. 4.1, délky modulu)</translation>
    </message>
    <message>
        <source>failed modules (stuck at 0)</source>
        <translation>selhané moduly (zaseknuté na 0)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1 stuck</source>
        <translation>%1 zaseknutý</translation>
    </message>
    <message>
        <source>%1 limp</source>
        <translation>%1 bez síly</translation>
    </message>
    <message>
        <source>%1 weak</source>
        <translation>%1 slabý</translation>
    </message>
</context>
<context>
    <name>loco::FailureMatrixJob</name>
    <message>
        <source>The robot has no modules.</source>
        <translation>Robot nemá žádné moduly.</translation>
    </message>
    <message>
        <source>No gait to evaluate.</source>
        <translation>Není žádná chůze k vyhodnocení.</translation>
    </message>
    <message>
        <source>Gait %1 was made for another robot.</source>
        <translation>Chůze %1 byla vytvořena pro jiného robota.</translation>
    </message>
</context>
<context>
    <name>loco::FailurePanel</name>
    <message>
        <source>Module %1</source>
        <translation>Modul %1</translation>
    </message>
    <message>
        <source> rad</source>
        <translation> rad</translation>
    </message>
    <message>
        <source>The robot is not valid; there is nothing to evaluate.</source>
        <translation>Robot není platný; není co vyhodnocovat.</translation>
    </message>
    <message>
        <source>travelling wave</source>
        <translation>postupná vlna</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Zrušeno.</translation>
    </message>
    <message>
        <source>Evaluation failed: %1</source>
        <translation>Vyhodnocení selhalo: %1</translation>
    </message>
    <message>
        <source>Evaluating…</source>
        <translation>Vyhodnocování…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Zrušit</translation>
    </message>
    <message>
        <source>Evaluate all combinations up to K</source>
        <translation>Vyhodnotit všechny kombinace až do K</translation>
    </message>
    <message>
        <source>Module</source>
        <translation>Modul</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Stav</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Hodnota</translation>
    </message>
    <message>
        <source>healthy</source>
        <translation>zdravý</translation>
    </message>
    <message>
        <source>stuck</source>
        <translation>zaseknutý</translation>
    </message>
    <message>
        <source>limp</source>
        <translation>volný</translation>
    </message>
    <message>
        <source>weak</source>
        <translation>slabý</translation>
    </message>
    <message>
        <source>Stuck: the angle the hinge is held at (rad, within ±π/2).
Weak: the fraction of the torque limit left (0..1).</source>
        <translation>Zaseknutý: úhel, ve kterém je kloub držen (rad, v rozsahu ±π/2).
Slabý: zbývající podíl limitu točivého momentu (0..1).</translation>
    </message>
    <message>
        <source>Reset all</source>
        <translation>Obnovit vše</translation>
    </message>
    <message>
        <source>Make every module healthy again.</source>
        <translation>Vrátit všechny moduly do zdravého stavu.</translation>
    </message>
    <message>
        <source>Train for these failures</source>
        <translation>Trénovat na tyto poruchy</translation>
    </message>
    <message>
        <source>Optimize a gait for the healthy robot and the current failures together.</source>
        <translation>Optimalizovat chůzi zároveň pro zdravého robota a pro aktuální poruchy.</translation>
    </message>
    <message>
        <source>&amp;K:</source>
        <translation>&amp;K:</translation>
    </message>
    <message>
        <source>At most this many modules stuck at 0 at once.</source>
        <translation>Nejvýše tolik modulů současně zaseknutých v úhlu 0.</translation>
    </message>
    <message>
        <source>&amp;Seconds:</source>
        <translation>&amp;Sekundy:</translation>
    </message>
    <message>
        <source>gait&apos;s own</source>
        <translation>podle chůze</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>All fitting gaits</source>
        <translation>Všechny vhodné chůze</translation>
    </message>
    <message>
        <source>Evaluate every gait made for this robot, not only the current one.</source>
        <translation>Vyhodnotit každou chůzi vytvořenou pro tohoto robota, nejen aktuální.</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Exportovat…</translation>
    </message>
    <message>
        <source>Robot reports</source>
        <translation>Hlášení robota</translation>
    </message>
    <message>
        <source>What the connected robot says is wrong with the module</source>
        <translation>Co připojený robot hlásí jako závadu modulu</translation>
    </message>
    <message>
        <source>Scenarios per gait: %1. Framed: each gait&apos;s worst case. Click a cell to play it.</source>
        <translation>Scénářů na chůzi: %1. V rámečku: nejhorší případ každé chůze. Kliknutím na buňku ji přehrajete.</translation>
    </message>
    <message>
        <source>Export failure map</source>
        <translation>Export mapy selhání</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG image (*.svg);;PDF document (*.pdf);;CSV table (*.csv)</source>
        <translation>Obrázek PNG (*.png);;Obrázek SVG (*.svg);;Dokument PDF (*.pdf);;Tabulka CSV (*.csv)</translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation>Nelze zapsat %1: %2</translation>
    </message>
    <message>
        <source>Could not write %1 (PNG, SVG, PDF or CSV by its suffix).</source>
        <translation>Nelze zapsat %1 (PNG, SVG, PDF nebo CSV podle přípony).</translation>
    </message>
    <message>
        <source>Playing %1 — %2.</source>
        <translation>Přehrává se %1 — %2.</translation>
    </message>
    <message>
        <source>Make module %1 healthy</source>
        <translation>Uzdravit modul %1</translation>
    </message>
    <message>
        <source>Mark module %1 %2</source>
        <translation>Označit modul %1: %2</translation>
    </message>
    <message>
        <source>Make every module healthy</source>
        <translation>Uzdravit všechny moduly</translation>
    </message>
    <message>
        <source>Play failure scenario %1</source>
        <translation>Přehrát scénář poruch %1</translation>
    </message>
    <message>
        <source>the current gait</source>
        <translation>aktuální chůze</translation>
    </message>
    <message>
        <source>Build gait library…</source>
        <translation>Sestavit knihovnu chůzí…</translation>
    </message>
    <message>
        <source>Optimise one gait for every failure scenario, for the robot to switch to when it diagnoses one.</source>
        <translation>Optimalizovat jednu chůzi pro každý scénář poruchy, na kterou robot přejde, když ho diagnostikuje.</translation>
    </message>
    <message>
        <source>Gait library: %1 scenarios, each with its own gait beside the healthy and the robust gait.</source>
        <translation>Knihovna chůzí: %1 scénářů, každý s vlastní chůzí vedle zdravé a robustní chůze.</translation>
    </message>
</context>
<context>
    <name>loco::GaitLibraryDialog</name>
    <message>
        <source>Failure modes, column %1: %2</source>
        <translation>Režimy poruch, sloupec %1: %2</translation>
    </message>
    <message>
        <source>The robot is not valid; there is nothing to build a library for.</source>
        <translation>Robot není platný; není pro co sestavit knihovnu.</translation>
    </message>
    <message numerus="yes">
        <source>Build a gait library for %1 (%n gait(s))</source>
        <translation>
            <numerusform>Sestavit knihovnu chůzí pro %1 (%n chůze)</numerusform>
            <numerusform>Sestavit knihovnu chůzí pro %1 (%n chůze)</numerusform>
            <numerusform>Sestavit knihovnu chůzí pro %1 (%n chůzí)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Done: %n gait(s) in the library, stored in the project.</source>
        <translation>
            <numerusform>Hotovo: %n chůze v knihovně, uložena v projektu.</numerusform>
            <numerusform>Hotovo: %n chůze v knihovně, uložené v projektu.</numerusform>
            <numerusform>Hotovo: %n chůzí v knihovně, uložených v projektu.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Keep a partial gait library (%n gait(s))</source>
        <translation>
            <numerusform>Ponechat neúplnou knihovnu chůzí (%n chůze)</numerusform>
            <numerusform>Ponechat neúplnou knihovnu chůzí (%n chůze)</numerusform>
            <numerusform>Ponechat neúplnou knihovnu chůzí (%n chůzí)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Cancelled. %n finished gait(s) kept in the project; Build resumes from them.</source>
        <translation>
            <numerusform>Zrušeno. %n hotová chůze zůstává v projektu; sestavení na ni naváže.</numerusform>
            <numerusform>Zrušeno. %n hotové chůze zůstávají v projektu; sestavení na ně naváže.</numerusform>
            <numerusform>Zrušeno. %n hotových chůzí zůstává v projektu; sestavení na ně naváže.</numerusform>
        </translation>
    </message>
    <message>
        <source>Cancelled before the first gait was finished.</source>
        <translation>Zrušeno dřív, než byla hotová první chůze.</translation>
    </message>
    <message>
        <source>The library could not be built: %1</source>
        <translation>Knihovnu nelze sestavit: %1</translation>
    </message>
    <message>
        <source>Building…</source>
        <translation>Sestavování…</translation>
    </message>
    <message>
        <source>healthy</source>
        <translation>zdravý</translation>
    </message>
    <message>
        <source>robust gait</source>
        <translation>robustní chůze</translation>
    </message>
    <message>
        <source>scoring healthy and robust gaits</source>
        <translation>hodnocení zdravé a robustní chůze</translation>
    </message>
    <message>
        <source>kept</source>
        <translation>ponecháno</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Zrušit</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Pokračovat</translation>
    </message>
    <message>
        <source>Build</source>
        <translation>Sestavit</translation>
    </message>
    <message>
        <source>Build gait library</source>
        <translation>Sestavit knihovnu chůzí</translation>
    </message>
    <message>
        <source>&amp;Failures:</source>
        <translation>&amp;Poruchy:</translation>
    </message>
    <message>
        <source>every single failure</source>
        <translation>každá jednotlivá porucha</translation>
    </message>
    <message>
        <source>single failures and pairs</source>
        <translation>jednotlivé poruchy a dvojice</translation>
    </message>
    <message>
        <source>&amp;Modes:</source>
        <translation>&amp;Režimy:</translation>
    </message>
    <message>
        <source>Failure modes, each tried on every module: stuck=ANGLE (rad), limp, weak=FRACTION; comma-separated, e.g. stuck=0,limp.</source>
        <translation>Režimy poruch, každý zkoušený na každém modulu: stuck=ÚHEL (rad), limp, weak=PODÍL; oddělené čárkou, např. stuck=0,limp.</translation>
    </message>
    <message>
        <source>&amp;Evaluations per scenario:</source>
        <translation>&amp;Vyhodnocení na scénář:</translation>
    </message>
    <message>
        <source>True evaluations of the default method for each scenario&apos;s gait.</source>
        <translation>Skutečná vyhodnocení výchozí metody pro chůzi každého scénáře.</translation>
    </message>
    <message>
        <source>S&amp;eed:</source>
        <translation>S&amp;emínko:</translation>
    </message>
    <message>
        <source>Scenario</source>
        <translation>Scénář</translation>
    </message>
    <message>
        <source>Evaluations</source>
        <translation>Vyhodnocení</translation>
    </message>
    <message>
        <source>Best fitness</source>
        <translation>Nejlepší fitness</translation>
    </message>
</context>
<context>
    <name>loco::GaitLibraryJob</name>
    <message>
        <source>The robot has no modules.</source>
        <translation>Robot nemá žádné moduly.</translation>
    </message>
    <message>
        <source>No failure scenario to build a gait for.</source>
        <translation>Žádný scénář poruchy, pro který sestavit chůzi.</translation>
    </message>
</context>
<context>
    <name>loco::GaitTable</name>
    <message>
        <source>Delete gait “%1”</source>
        <translation>Smazat chůzi „%1“</translation>
    </message>
    <message>
        <source>&amp;Rename</source>
        <translation>&amp;Přejmenovat</translation>
    </message>
    <message>
        <source>Rename the selected gait (F2)</source>
        <translation>Přejmenovat vybranou chůzi (F2)</translation>
    </message>
    <message>
        <source>&amp;Delete</source>
        <translation>&amp;Smazat</translation>
    </message>
    <message>
        <source>Delete the selected gait; Undo brings it back (Delete)</source>
        <translation>Smazat vybranou chůzi; Zpět ji vrátí (Delete)</translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation>Nelze zapsat %1: %2</translation>
    </message>
    <message>
        <source>Export gait table</source>
        <translation>Export tabulky chůzí</translation>
    </message>
    <message>
        <source>CSV table (*.csv)</source>
        <translation>Tabulka CSV (*.csv)</translation>
    </message>
    <message>
        <source>Gait Table as &amp;CSV…</source>
        <translation>Tabulka chůzí jako &amp;CSV…</translation>
    </message>
    <message>
        <source>Write the gait table, as sorted, to a CSV file</source>
        <translation>Zapsat tabulku chůzí, jak je seřazena, do souboru CSV</translation>
    </message>
</context>
<context>
    <name>loco::GaitTableModel</name>
    <message>
        <source>unknown</source>
        <translation>neznámý</translation>
    </message>
    <message>
        <source>%1, seed %2</source>
        <translation>%1, semínko %2</translation>
    </message>
    <message>
        <source>Made for another shape: %1 (modules: %2). It can be selected but not played.</source>
        <translation>Vytvořena pro jiný tvar: %1 (moduly: %2). Lze ji vybrat, ale ne přehrát.</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Název</translation>
    </message>
    <message>
        <source>CPG</source>
        <translation>CPG</translation>
    </message>
    <message>
        <source>Rename gait “%1” to “%2”</source>
        <translation>Přejmenovat chůzi „%1“ na „%2“</translation>
    </message>
    <message>
        <source>The thesis&apos;s hand-set travelling wave for this robot (c = −3, A = π/5, f = 0.2 Hz): what plays when no gait is chosen. It follows the robot&apos;s shape and can be pushed to the robot like any gait.</source>
        <translation>Ručně nastavená postupná vlna z práce pro tohoto robota (c = −3, A = π/5, f = 0,2 Hz): přehrává se, když není zvolena žádná chůze. Řídí se tvarem robota a lze ji nahrát do robota jako každou chůzi.</translation>
    </message>
    <message>
        <source>Travelling wave (built in)</source>
        <translation>Postupná vlna (vestavěná)</translation>
    </message>
    <message>
        <source>training (%1)</source>
        <translation>trénink (%1)</translation>
    </message>
    <message>
        <source>failure map (%1)</source>
        <translation>mapa poruch (%1)</translation>
    </message>
    <message>
        <source>Being simulated in the background…</source>
        <translation>Simuluje se na pozadí…</translation>
    </message>
    <message>
        <source>The healthy robot over %1 s of gait, %2, with the gait&apos;s own physics.</source>
        <translation>Zdravý robot během %1 s chůze, %2, s vlastní fyzikou chůze.</translation>
    </message>
    <message>
        <source>The plausibility guard stopped the run: the fitness is that of an unstable run.</source>
        <translation>Kontrola věrohodnosti běh zastavila: fitness je fitness nestabilního běhu.</translation>
    </message>
    <message>
        <source>Trained on the healthy robot: evaluate it on the failure map (Failures dock) to fill these.</source>
        <translation>Trénována na zdravém robotu: vyhodnoťte ji v mapě poruch (panel Poruchy) a hodnoty se doplní.</translation>
    </message>
    <message numerus="yes">
        <source>Over the %n scenario(s) it was trained on (%1).</source>
        <translation>
            <numerusform>Přes %n scénář, na kterém byla trénována (%1).</numerusform>
            <numerusform>Přes %n scénáře, na kterých byla trénována (%1).</numerusform>
            <numerusform>Přes %n scénářů, na kterých byla trénována (%1).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Over the %n scenario(s) of the failure map it was last evaluated on.</source>
        <translation>
            <numerusform>Přes %n scénář mapy poruch, na které byla naposledy vyhodnocena.</numerusform>
            <numerusform>Přes %n scénáře mapy poruch, na které byla naposledy vyhodnocena.</numerusform>
            <numerusform>Přes %n scénářů mapy poruch, na které byla naposledy vyhodnocena.</numerusform>
        </translation>
    </message>
    <message>
        <source>Worst: %1 (%2).</source>
        <translation>Nejhorší: %1 (%2).</translation>
    </message>
    <message>
        <source>%1 m (a format 1 gait: metres)</source>
        <translation>%1 m (chůze formátu 1: metry)</translation>
    </message>
    <message numerus="yes">
        <source>Recorded fitness: %1, the %2 over its %n training scenario(s).</source>
        <translation>
            <numerusform>Zaznamenaná fitness: %1, %2 přes její %n trénovací scénář.</numerusform>
            <numerusform>Zaznamenaná fitness: %1, %2 přes její %n trénovací scénáře.</numerusform>
            <numerusform>Zaznamenaná fitness: %1, %2 přes jejích %n trénovacích scénářů.</numerusform>
        </translation>
    </message>
    <message>
        <source>Recorded fitness: %1.</source>
        <translation>Zaznamenaná fitness: %1.</translation>
    </message>
    <message>
        <source>Measured on the robot after a run (Hardware dock); the simulation&apos;s Δx is %1 m.</source>
        <translation>Naměřeno na robotu po běhu (panel Hardware); Δx simulace je %1 m.</translation>
    </message>
    <message>
        <source>not known yet</source>
        <translation>zatím neznámé</translation>
    </message>
    <message>
        <source>No run on the robot recorded: run it from the Hardware dock and record how far it went.</source>
        <translation>Žádný běh na robotu není zapsán: spusťte chůzi z panelu Hardware a zapište, jak daleko robot došel.</translation>
    </message>
    <message>
        <source>Δx (m)</source>
        <translation>Δx (m)</translation>
    </message>
    <message>
        <source>Heading (°)</source>
        <translation>Změna směru (°)</translation>
    </message>
    <message>
        <source>Healthy fitness</source>
        <translation>Fitness zdravého</translation>
    </message>
    <message>
        <source>Worst</source>
        <translation>Nejhorší</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>Průměr</translation>
    </message>
    <message>
        <source>Scenarios</source>
        <translation>Scénáře</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Metoda</translation>
    </message>
    <message>
        <source>Budget</source>
        <translation>Rozpočet</translation>
    </message>
    <message>
        <source>Robot Δx (m)</source>
        <translation>Δx robota (m)</translation>
    </message>
    <message>
        <source>How far the healthy robot moved along x over the gait&apos;s duration (mean over its modules), simulated with the gait&apos;s own physics.</source>
        <translation>Jak daleko se zdravý robot posunul ve směru x za dobu chůze (průměr přes jeho moduly), simulováno s vlastní fyzikou chůze.</translation>
    </message>
    <message>
        <source>The healthy robot&apos;s heading change over the gait (counter-clockwise positive).</source>
        <translation>Změna směru zdravého robota během chůze (kladná proti směru hodinových ručiček).</translation>
    </message>
    <message>
        <source>Eq. 4.1 on the healthy robot, in module lengths: one simulation of the gait, whatever it was trained on, so every row compares.</source>
        <translation>Rov. 4.1 na zdravém robotu v délkách modulu: jedna simulace chůze, ať byla trénována na čemkoli, takže lze porovnat každý řádek.</translation>
    </message>
    <message>
        <source>Eq. 4.1 (module lengths) under the gait&apos;s scenarios: the failures it was trained on, or for a gait trained on the healthy robot those of the failure map it was last evaluated on (each over the gait&apos;s own duration). The Scenarios column says which and how many.</source>
        <translation>Rov. 4.1 (délky modulu) ve scénářích chůze: poruchy, na kterých byla trénována, nebo u chůze trénované na zdravém robotu scénáře mapy poruch, na které byla naposledy vyhodnocena (vždy za vlastní dobu chůze). Sloupec Scénáře říká které a kolik.</translation>
    </message>
    <message>
        <source>What made the gait, with its seed; the tooltip has every setting and the score the run recorded.</source>
        <translation>Co chůzi vytvořilo, se semínkem; bublina ukáže všechna nastavení a skóre, které zaznamenal běh.</translation>
    </message>
    <message>
        <source>True evaluations (simulations) the run that made the gait spent.</source>
        <translation>Skutečná vyhodnocení (simulace), která spotřeboval běh, jenž chůzi vytvořil.</translation>
    </message>
    <message>
        <source>How far the real robot went with the gait, as recorded in the Hardware dock after a run.</source>
        <translation>Jak daleko skutečný robot s chůzí došel, jak to bylo po běhu zapsáno v panelu Hardware.</translation>
    </message>
    <message numerus="yes">
        <source>Over the %n physics drawn from the ranges: mean Δx %1 m, worst %2 m (fitness mean %3, worst %4).</source>
        <translation>
            <numerusform>Pod %n fyzikou vylosovanou z rozsahů: průměrné Δx %1 m, nejhorší %2 m (fitness průměr %3, nejhorší %4).</numerusform>
            <numerusform>Pod %n fyzikami vylosovanými z rozsahů: průměrné Δx %1 m, nejhorší %2 m (fitness průměr %3, nejhorší %4).</numerusform>
            <numerusform>Pod %n fyzikami vylosovanými z rozsahů: průměrné Δx %1 m, nejhorší %2 m (fitness průměr %3, nejhorší %4).</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>loco::HardwarePanel</name>
    <message>
        <source>Not connected.</source>
        <translation>Nepřipojeno.</translation>
    </message>
    <message>
        <source>Not a robot link: %1</source>
        <translation>Nejde o spojení s robotem: %1</translation>
    </message>
    <message>
        <source>Reconnecting, attempt %1 (%2)…</source>
        <translation>Opětovné připojování, pokus %1 (%2)…</translation>
    </message>
    <message>
        <source>Pushed “%1” to %2; the robot verified it (SHA-256 %3).</source>
        <translation>Chůze „%1“ byla odeslána do %2; robot ji ověřil (SHA-256 %3).</translation>
    </message>
    <message>
        <source>The robot refused the gait: %1</source>
        <translation>Robot chůzi odmítl: %1</translation>
    </message>
    <message>
        <source>Push failed: %1</source>
        <translation>Odeslání selhalo: %1</translation>
    </message>
    <message>
        <source>%1 acknowledged the emergency stop. Stop clears it.</source>
        <translation>%1: nouzové zastavení potvrzeno. Zrušíte jej tlačítkem Zastavit.</translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation>Chyba: %1</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Připojování k %1…</translation>
    </message>
    <message>
        <source>Disconnected from %1.</source>
        <translation>Odpojeno od %1.</translation>
    </message>
    <message>
        <source>Connected to %1.</source>
        <translation>Připojeno k %1.</translation>
    </message>
    <message>
        <source>Could not simulate the gait for comparison: %1</source>
        <translation>Chůzi nelze pro porovnání simulovat: %1</translation>
    </message>
    <message>
        <source>Starting “%1” on the modules&apos; oscillators…</source>
        <translation>Spouštění chůze „%1“ na oscilátorech modulů…</translation>
    </message>
    <message>
        <source>The gait&apos;s parameters do not make a CPG.</source>
        <translation>Z parametrů chůze nelze sestavit CPG.</translation>
    </message>
    <message>
        <source>Starting “%1”, streamed at %2 Hz…</source>
        <translation>Spouštění chůze „%1“ se streamováním na %2 Hz…</translation>
    </message>
    <message>
        <source>Stopping…</source>
        <translation>Zastavování…</translation>
    </message>
    <message>
        <source>Emergency stop sent to %1.</source>
        <translation>Nouzové zastavení odesláno do %1.</translation>
    </message>
    <message>
        <source>“%1” is running on %2.</source>
        <translation>Chůze „%1“ běží na %2.</translation>
    </message>
    <message>
        <source>%1 stopped.</source>
        <translation>%1: zastaveno.</translation>
    </message>
    <message>
        <source>%1 refused %2: %3</source>
        <translation>%1: zpráva %2 odmítnuta: %3</translation>
    </message>
    <message>
        <source>tracking</source>
        <translation>chyba sledování</translation>
    </message>
    <message>
        <source>disabled</source>
        <translation>vypnutý</translation>
    </message>
    <message>
        <source>clamped</source>
        <translation>omezený</translation>
    </message>
    <message>
        <source>stuck</source>
        <translation>zaseknutý</translation>
    </message>
    <message>
        <source>limp</source>
        <translation>volný</translation>
    </message>
    <message>
        <source>weak</source>
        <translation>slabý</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Odpojit</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Připojit</translation>
    </message>
    <message>
        <source>Close the link to the robot (a running gait is stopped first)</source>
        <translation>Ukončit spojení s robotem (běžící chůze se nejprve zastaví)</translation>
    </message>
    <message>
        <source>Open the link to the robot at this URL</source>
        <translation>Navázat spojení s robotem na této adrese URL</translation>
    </message>
    <message>
        <source>Current gait: %1 (%2)</source>
        <translation>Aktuální chůze: %1 (%2)</translation>
    </message>
    <message>
        <source>Current gait: none</source>
        <translation>Aktuální chůze: žádná</translation>
    </message>
    <message>
        <source>On the robot: %1</source>
        <translation>V robotovi: %1</translation>
    </message>
    <message>
        <source>Connect to a robot first.</source>
        <translation>Nejprve se připojte k robotovi.</translation>
    </message>
    <message>
        <source>The robot is not the document&apos;s organism: %1</source>
        <translation>Robot neodpovídá organismu v dokumentu: %1</translation>
    </message>
    <message>
        <source>A push is in progress.</source>
        <translation>Probíhá odesílání.</translation>
    </message>
    <message>
        <source>The robot is moving; stop it first.</source>
        <translation>Robot se pohybuje; nejprve jej zastavte.</translation>
    </message>
    <message>
        <source>Upload the current gait. It was made for %1, not for this robot: the robot will refuse it.</source>
        <translation>Nahrát aktuální chůzi. Byla vytvořena pro %1, ne pro tohoto robota: robot ji odmítne.</translation>
    </message>
    <message>
        <source>Upload the current gait; the robot verifies it (SHA-256) before it accepts it</source>
        <translation>Nahrát aktuální chůzi; robot ji před přijetím ověří (SHA-256)</translation>
    </message>
    <message>
        <source>Push a gait first.</source>
        <translation>Nejprve odešlete chůzi.</translation>
    </message>
    <message>
        <source>The gait is already running.</source>
        <translation>Chůze již běží.</translation>
    </message>
    <message>
        <source>Emergency stop active: press Stop to clear it.</source>
        <translation>Nouzové zastavení je aktivní: zrušíte jej tlačítkem Zastavit.</translation>
    </message>
    <message>
        <source>Run the pushed gait on the modules&apos; own oscillators</source>
        <translation>Spustit odeslanou chůzi na vlastních oscilátorech modulů</translation>
    </message>
    <message>
        <source>Run the pushed gait: its coupled CPG is integrated here and streamed</source>
        <translation>Spustit odeslanou chůzi: její vázané CPG se počítá zde a streamuje se do robota</translation>
    </message>
    <message>
        <source>Stop the gait: the modules return to 0; also clears an emergency stop</source>
        <translation>Zastavit chůzi: moduly se vrátí do 0; zároveň zruší nouzové zastavení</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Spojení</translation>
    </message>
    <message>
        <source>&amp;URL:</source>
        <translation>&amp;URL:</translation>
    </message>
    <message>
        <source>tcp://HOST:PORT or serial:DEVICE?baud=115200</source>
        <translation>tcp://HOST:PORT nebo serial:DEVICE?baud=115200</translation>
    </message>
    <message>
        <source>Gait</source>
        <translation>Chůze</translation>
    </message>
    <message>
        <source>&amp;Push</source>
        <translation>&amp;Odeslat</translation>
    </message>
    <message>
        <source>Upload progress</source>
        <translation>Průběh nahrávání</translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation>&amp;Spustit</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>Zastav&amp;it</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>NOUZOVÉ ZASTAVENÍ</translation>
    </message>
    <message>
        <source>Freeze every module where it is now (Esc)</source>
        <translation>Zastavit každý modul v jeho aktuální poloze (Esc)</translation>
    </message>
    <message>
        <source>The link to the robot was lost at %1 while “%2” was running; the robot was last told: %3. Its watchdog stops it when the studio falls silent. </source>
        <translation>Spojení s robotem se ztratilo v %1, když běžela chůze „%2“; robot naposledy dostal: %3. Jeho watchdog ho zastaví, když studio zmlkne. </translation>
    </message>
    <message>
        <source>nothing yet</source>
        <translation>zatím nic</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>nouzové zastavení</translation>
    </message>
    <message>
        <source>The link is back: emergency stop sent to %1.</source>
        <translation>Spojení je zpět: nouzové zastavení odesláno na %1.</translation>
    </message>
    <message>
        <source>The link is back.</source>
        <translation>Spojení je zpět.</translation>
    </message>
    <message>
        <source>upload “%1”</source>
        <translation>nahrání „%1“</translation>
    </message>
    <message>
        <source>start “%1”</source>
        <translation>spuštění „%1“</translation>
    </message>
    <message>
        <source>start “%1”, then its streamed setpoints</source>
        <translation>spuštění „%1“ a pak jeho streamované žádané hodnoty</translation>
    </message>
    <message>
        <source>stop</source>
        <translation>zastavení</translation>
    </message>
    <message>
        <source>Emergency stop: the link is down; it is sent the moment the link is back.</source>
        <translation>Nouzové zastavení: spojení je přerušené; odešle se, jakmile se spojení obnoví.</translation>
    </message>
    <message>
        <source>The robot is not valid, so there is no gait to push.</source>
        <translation>Robot není platný, takže není co nahrát.</translation>
    </message>
    <message>
        <source>Connected to %1, an unpaired robot: it obeys anyone who can reach it. Give it a key (loco-robotd --key-file) and pair with it.</source>
        <translation>Připojeno k %1, nespárovanému robotovi: poslechne každého, kdo se k němu dostane. Dejte mu klíč (loco-robotd --key-file) a spárujte se s ním.</translation>
    </message>
    <message>
        <source>Connected to %1, which takes commands only from paired studios: choose Pair… and enter the pairing code the robot printed. Its telemetry and the emergency stop work meanwhile.</source>
        <translation>Připojeno k %1, který přijímá příkazy jen od spárovaných studií: zvolte Spárovat… a zadejte párovací kód, který robot vypsal. Telemetrie a nouzové zastavení mezitím fungují.</translation>
    </message>
    <message>
        <source>Pair with %1</source>
        <translation>Spárovat s %1</translation>
    </message>
    <message>
        <source>Pairing code (64 hex digits, as the robot printed it):</source>
        <translation>Párovací kód (64 šestnáctkových číslic, jak jej robot vypsal):</translation>
    </message>
    <message>
        <source>Not a pairing code: it has 64 hex digits, in groups of 4 separated by “-” as the robot prints it.</source>
        <translation>Toto není párovací kód: má 64 šestnáctkových číslic ve skupinách po 4 oddělených „-“, jak jej robot vypisuje.</translation>
    </message>
    <message>
        <source>Checking the pairing code with %1…</source>
        <translation>Ověřuji párovací kód u %1…</translation>
    </message>
    <message>
        <source>Paired with %1: commands to it are signed from now on.</source>
        <translation>Spárováno s %1: příkazy pro něj jsou od teď podepsané.</translation>
    </message>
    <message>
        <source>Paired for this link, but the pairing could not be stored: %1</source>
        <translation>Spárováno pro toto spojení, ale párování nelze uložit: %1</translation>
    </message>
    <message>
        <source>Pair again, with a new code (the robot&apos;s key changed)</source>
        <translation>Spárovat znovu s novým kódem (klíč robota se změnil)</translation>
    </message>
    <message>
        <source>Enter the pairing code the robot printed, so this studio may move it</source>
        <translation>Zadejte párovací kód, který robot vypsal, aby jím toto studio mohlo hýbat</translation>
    </message>
    <message>
        <source>Connect to a robot that requires pairing first</source>
        <translation>Nejprve se připojte k robotovi, který vyžaduje spárování</translation>
    </message>
    <message>
        <source>P&amp;air…</source>
        <translation>Spá&amp;rovat…</translation>
    </message>
    <message numerus="yes">
        <source>Pushing “%1” (%n byte(s)) to %2…</source>
        <translation>
            <numerusform>Odesílání chůze „%1“ (%n bajt) do %2…</numerusform>
            <numerusform>Odesílání chůze „%1“ (%n bajty) do %2…</numerusform>
            <numerusform>Odesílání chůze „%1“ (%n bajtů) do %2…</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 takes commands only from paired studios: choose Pair… and enter the pairing code the robot printed.</source>
        <translation>%1 přijímá příkazy jen od spárovaných studií: zvolte Spárovat… a zadejte párovací kód, který robot vypsal.</translation>
    </message>
    <message>
        <source>Wrong code: %1 did not accept this pairing code. Enter the code the robot printed when its key was made; nothing was stored.</source>
        <translation>Chybný kód: %1 tento párovací kód nepřijal. Zadejte kód, který robot vypsal, když vznikal jeho klíč; nic nebylo uloženo.</translation>
    </message>
    <message>
        <source>This robot takes commands only from paired studios: choose Pair… first.</source>
        <translation>Tento robot přijímá příkazy jen od spárovaných studií: nejprve zvolte Spárovat…</translation>
    </message>
    <message>
        <source>The emergency stop works meanwhile.</source>
        <translation>Nouzové zastavení mezitím funguje.</translation>
    </message>
    <message>
        <source>the healthy robot</source>
        <translation>zdravého robota</translation>
    </message>
    <message>
        <source>adapt to failures</source>
        <translation>přizpůsobit se poruchám</translation>
    </message>
    <message>
        <source>do not adapt to failures</source>
        <translation>nepřizpůsobovat se poruchám</translation>
    </message>
    <message>
        <source>The robot no longer switches gaits by its diagnosis; it keeps the gait it plays.</source>
        <translation>Robot už nepřepíná chůze podle své diagnózy; ponechá si chůzi, kterou hraje.</translation>
    </message>
    <message>
        <source>The robot switches to its library&apos;s gait for the failure it diagnoses.</source>
        <translation>Robot přejde na chůzi ze své knihovny pro poruchu, kterou diagnostikuje.</translation>
    </message>
    <message>
        <source>Push to upload the gait library; the robot then switches by its diagnosis.</source>
        <translation>Odešlete knihovnu chůzí; robot pak přepíná podle své diagnózy.</translation>
    </message>
    <message numerus="yes">
        <source>Pushing the gait library (%n gait(s)) to %1…</source>
        <translation>
            <numerusform>Odesílání knihovny chůzí (%n chůze) do %1…</numerusform>
            <numerusform>Odesílání knihovny chůzí (%n chůze) do %1…</numerusform>
            <numerusform>Odesílání knihovny chůzí (%n chůzí) do %1…</numerusform>
        </translation>
    </message>
    <message>
        <source>upload the gait library</source>
        <translation>nahrání knihovny chůzí</translation>
    </message>
    <message numerus="yes">
        <source>gait library (%n gait(s))</source>
        <translation>
            <numerusform>knihovna chůzí (%n chůze)</numerusform>
            <numerusform>knihovna chůzí (%n chůze)</numerusform>
            <numerusform>knihovna chůzí (%n chůzí)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Pushed the gait library (%n gait(s)) to %1; it switches by its own diagnosis.</source>
        <translation>
            <numerusform>Knihovna chůzí (%n chůze) odeslána do %1; přepíná podle vlastní diagnózy.</numerusform>
            <numerusform>Knihovna chůzí (%n chůze) odeslána do %1; přepíná podle vlastní diagnózy.</numerusform>
            <numerusform>Knihovna chůzí (%n chůzí) odeslána do %1; přepíná podle vlastní diagnózy.</numerusform>
        </translation>
    </message>
    <message>
        <source>library %1</source>
        <translation>knihovna %1</translation>
    </message>
    <message>
        <source>playing library gait for %1</source>
        <translation>hraje chůze z knihovny pro %1</translation>
    </message>
    <message>
        <source>robust</source>
        <translation>robustní</translation>
    </message>
    <message>
        <source>robust gait: no library gait for %1</source>
        <translation>robustní chůze: v knihovně není chůze pro %1</translation>
    </message>
    <message>
        <source>kept</source>
        <translation>ponecháno</translation>
    </message>
    <message>
        <source>kept the current gait: no library or robust gait for %1</source>
        <translation>ponechána aktuální chůze: pro %1 není chůze v knihovně ani robustní chůze</translation>
    </message>
    <message>
        <source>Robot at %1 s: %2.</source>
        <translation>Robot v %1 s: %2.</translation>
    </message>
    <message>
        <source>Push uploads the document&apos;s gait library; the robot switches by itself to the gait of the failure it diagnoses, also when this studio is gone.</source>
        <translation>Odeslat nahraje knihovnu chůzí dokumentu; robot sám přejde na chůzi pro poruchu, kterou diagnostikuje, i když studio není připojeno.</translation>
    </message>
    <message>
        <source>Build a gait library for this robot first (Failures dock ▸ Build gait library…).</source>
        <translation>Nejprve sestavte knihovnu chůzí pro tohoto robota (panel Poruchy ▸ Sestavit knihovnu chůzí…).</translation>
    </message>
    <message>
        <source>Adapt to failures on the robot</source>
        <translation>Přizpůsobit se poruchám na robotu</translation>
    </message>
    <message>
        <source>Upload the document&apos;s gait library; the robot verifies it and switches by its diagnosis</source>
        <translation>Nahrát knihovnu chůzí dokumentu; robot ji ověří a přepíná podle své diagnózy</translation>
    </message>
    <message>
        <source>At %1 s of the gait: %2.</source>
        <translation>V %1 s chůze: %2.</translation>
    </message>
</context>
<context>
    <name>loco::HistoryFile</name>
    <message>
        <source>not a history CSV: the header has no &quot;%1&quot; column</source>
        <translation>nejde o CSV s historií: hlavička nemá sloupec „%1“</translation>
    </message>
    <message>
        <source>a value is not a number</source>
        <translation>některá hodnota není číslo</translation>
    </message>
    <message>
        <source>the file is empty</source>
        <translation>soubor je prázdný</translation>
    </message>
    <message>
        <source>not a checkpoint: it has no &quot;history&quot; list</source>
        <translation>nejde o kontrolní bod: chybí seznam „history“</translation>
    </message>
    <message>
        <source>corrupt checkpoint: a history entry is not an object</source>
        <translation>poškozený kontrolní bod: položka historie není objekt</translation>
    </message>
    <message numerus="yes">
        <source>expected %n value(s), found %1</source>
        <translation>
            <numerusform>očekávána %n hodnota, nalezeno %1</numerusform>
            <numerusform>očekávány %n hodnoty, nalezeno %1</numerusform>
            <numerusform>očekáváno %n hodnot, nalezeno %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>loco::LibraryMatrix</name>
    <message>
        <source>healthy gait</source>
        <translation>zdravá chůze</translation>
    </message>
    <message>
        <source>robust gait</source>
        <translation>robustní chůze</translation>
    </message>
    <message>
        <source>library gait</source>
        <translation>chůze z knihovny</translation>
    </message>
</context>
<context>
    <name>loco::MainWindow</name>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Soubor</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Otevřít…</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Otevřít &amp;nedávné</translation>
    </message>
    <message>
        <source>&amp;Clear List</source>
        <translation>&amp;Vymazat seznam</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Ukončit</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Nastavení</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Jazyk</translation>
    </message>
    <message>
        <source>English</source>
        <translation>English</translation>
    </message>
    <message>
        <source>Čeština</source>
        <translation>Čeština</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Nápověda</translation>
    </message>
    <message>
        <source>&amp;About LocoStudio</source>
        <translation>&amp;O aplikaci LocoStudio</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>O &amp;Qt</translation>
    </message>
    <message>
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <source>No recent files</source>
        <translation>Žádné nedávné soubory</translation>
    </message>
    <message>
        <source>About LocoStudio</source>
        <translation>O aplikaci LocoStudio</translation>
    </message>
    <message>
        <source>&lt;h3&gt;LocoStudio %1&lt;/h3&gt;&lt;p&gt;A studio for modular-robot locomotion: design robots of cube modules, simulate them, optimize the central pattern generators that drive them, and push the gaits to real robots.&lt;/p&gt;&lt;p&gt;The method follows the diploma thesis &lt;i&gt;Locomotion Generation for Modular Robots&lt;/i&gt; (CTU Prague, 2015).&lt;/p&gt;</source>
        <translation>&lt;h3&gt;LocoStudio %1&lt;/h3&gt;&lt;p&gt;Studio pro lokomoci modulárních robotů: navrhujte roboty z krychlových modulů, simulujte je, optimalizujte centrální generátory vzorů, které je pohánějí, a nahrajte chůzi do skutečných robotů.&lt;/p&gt;&lt;p&gt;Metoda vychází z diplomové práce &lt;i&gt;Locomotion Generation for Modular Robots&lt;/i&gt; (ČVUT v Praze, 2015).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Modules: %1 · hash %2</source>
        <translation>Moduly: %1 · hash %2</translation>
    </message>
    <message>
        <source>Simulation %1× real time</source>
        <translation>Simulace %1× reálného času</translation>
    </message>
    <message>
        <source>%1 frames/s</source>
        <translation>%1 snímků/s</translation>
    </message>
    <message>
        <source>Optimization</source>
        <translation>Optimalizace</translation>
    </message>
    <message numerus="yes">
        <source>The optimizer will train on %n scenario(s).</source>
        <translation>
            <numerusform>Optimalizátor bude trénovat na %n scénáři.</numerusform>
            <numerusform>Optimalizátor bude trénovat na %n scénářích.</numerusform>
            <numerusform>Optimalizátor bude trénovat na %n scénářích.</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;New Project</source>
        <translation>No&amp;vý projekt</translation>
    </message>
    <message>
        <source>Start a new, empty project (Ctrl+N)</source>
        <translation>Založit nový, prázdný projekt (Ctrl+N)</translation>
    </message>
    <message>
        <source>Open a robot (.grid) or a project (.locoproj) (Ctrl+O)</source>
        <translation>Otevřít robota (.grid) nebo projekt (.locoproj) (Ctrl+O)</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>U&amp;ložit</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Uložit &amp;jako…</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>Úpr&amp;avy</translation>
    </message>
    <message>
        <source>Undo the last edit (Ctrl+Z)</source>
        <translation>Vrátit poslední úpravu (Ctrl+Z)</translation>
    </message>
    <message>
        <source>Redo (Ctrl+Shift+Z)</source>
        <translation>Znovu provést (Ctrl+Shift+Z)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Zobrazení</translation>
    </message>
    <message>
        <source>&amp;Play</source>
        <translation>&amp;Přehrát</translation>
    </message>
    <message>
        <source>Play or pause the simulation (Ctrl+Space)</source>
        <translation>Spustit nebo pozastavit simulaci (Ctrl+Space)</translation>
    </message>
    <message>
        <source>&amp;Restart</source>
        <translation>&amp;Restartovat</translation>
    </message>
    <message>
        <source>Restart the gait from the start pose (Ctrl+Home)</source>
        <translation>Spustit chůzi znovu z výchozí polohy (Ctrl+Home)</translation>
    </message>
    <message>
        <source>Reset &amp;Camera</source>
        <translation>Obnovit &amp;kameru</translation>
    </message>
    <message>
        <source>Frame the robot again (Ctrl+0)</source>
        <translation>Znovu zabrat celého robota (Ctrl+0)</translation>
    </message>
    <message>
        <source>Main Toolbar</source>
        <translation>Hlavní panel nástrojů</translation>
    </message>
    <message>
        <source>Organism</source>
        <translation>Organismus</translation>
    </message>
    <message>
        <source>Optimizer</source>
        <translation>Optimalizátor</translation>
    </message>
    <message>
        <source>Failures</source>
        <translation>Poruchy</translation>
    </message>
    <message>
        <source>Gaits</source>
        <translation>Chůze</translation>
    </message>
    <message>
        <source>Progress</source>
        <translation>Průběh</translation>
    </message>
    <message>
        <source>Signals</source>
        <translation>Signály</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Bez názvu</translation>
    </message>
    <message>
        <source>%1[*] — LocoStudio</source>
        <translation>%1[*] — LocoStudio</translation>
    </message>
    <message>
        <source>The robot is not valid yet</source>
        <translation>Robot zatím není platný</translation>
    </message>
    <message>
        <source>Save the project, or the robot file it came from (Ctrl+S)</source>
        <translation>Uložit projekt nebo soubor robota, ze kterého pochází (Ctrl+S)</translation>
    </message>
    <message>
        <source>Save as a project (.locoproj) or as a robot file (.grid) (Ctrl+Shift+S)</source>
        <translation>Uložit jako projekt (.locoproj) nebo jako soubor robota (.grid) (Ctrl+Shift+S)</translation>
    </message>
    <message>
        <source>&amp;Hardware</source>
        <translation>&amp;Hardware</translation>
    </message>
    <message>
        <source>&amp;Calibrate…</source>
        <translation>&amp;Kalibrovat…</translation>
    </message>
    <message>
        <source>Fit the simulator&apos;s physics to the connected robot (test motions, a minute)</source>
        <translation>Přizpůsobit fyziku simulátoru připojenému robotu (zkušební pohyby, asi minuta)</translation>
    </message>
    <message>
        <source>Export &amp;Clip…</source>
        <translation>Exportovat &amp;klip…</translation>
    </message>
    <message>
        <source>Save the gait in the view as an animated GIF or MP4 (Ctrl+Shift+E)</source>
        <translation>Uložit zobrazenou chůzi jako animovaný GIF nebo MP4 (Ctrl+Shift+E)</translation>
    </message>
    <message>
        <source>Exporting clips needs ffmpeg: install Debian&apos;s ffmpeg package</source>
        <translation>Export klipů vyžaduje ffmpeg: nainstalujte balíček ffmpeg z Debianu</translation>
    </message>
    <message>
        <source>Hardware</source>
        <translation>Hardware</translation>
    </message>
    <message>
        <source>Nothing is playing: the robot is not valid yet.</source>
        <translation>Nic se nepřehrává: robot zatím není platný.</translation>
    </message>
    <message>
        <source>Saved the clip %1</source>
        <translation>Klip uložen: %1</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>&amp;Zpět %1</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Zpět</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>Z&amp;novu %1</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>Z&amp;novu</translation>
    </message>
    <message>
        <source>%1 (in %2)</source>
        <translation>%1 (v %2)</translation>
    </message>
    <message>
        <source>The robot for ROS and MuJoCo, as loco export urdf writes it</source>
        <translation>Robot pro ROS a MuJoCo, jak jej zapisuje loco export urdf</translation>
    </message>
    <message>
        <source>The gait&apos;s CPG as one C99 file for module firmware, as loco export c writes it</source>
        <translation>CPG chůze jako jeden soubor C99 pro firmware modulů, jak jej zapisuje loco export c</translation>
    </message>
    <message>
        <source>The gait as a JSON file for loco and other projects</source>
        <translation>Chůze jako soubor JSON pro loco a jiné projekty</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Export</translation>
    </message>
    <message>
        <source>Robot as &amp;URDF…</source>
        <translation>Robot jako &amp;URDF…</translation>
    </message>
    <message>
        <source>Current Gait as &amp;Firmware C…</source>
        <translation>Aktuální chůze jako &amp;firmware v C…</translation>
    </message>
    <message>
        <source>Current &amp;Gait File…</source>
        <translation>Soubor aktuální &amp;chůze…</translation>
    </message>
    <message>
        <source>LocoStudio &amp;User Guide</source>
        <translation>&amp;Uživatelská příručka LocoStudia</translation>
    </message>
    <message>
        <source>A short guide to the studio (F1)</source>
        <translation>Krátký průvodce studiem (F1)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Organism&lt;/b&gt;: draw the robot on the grid (left click places, right click erases, R rotates) or pick a shape from the library below; Suggest shapes… searches shapes and their gaits together and lists the best.</source>
        <translation>&lt;b&gt;Organismus&lt;/b&gt;: nakreslete robota na mřížku (levé tlačítko umisťuje, pravé maže, R otáčí) nebo vyberte tvar z knihovny níže; Navrhnout tvary… hledá tvary spolu s jejich chůzemi a ukáže nejlepší.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Optimizer&lt;/b&gt;: tune the CPG&apos;s parameters with PSO, GA, their fitness-estimation variants, CMA-ES or the hybrid. The best gait lands in the Gaits dock.</source>
        <translation>&lt;b&gt;Optimalizátor&lt;/b&gt;: laďte parametry CPG metodami PSO, GA, jejich variantami s odhadem fitness, CMA-ES nebo hybridem. Nejlepší chůze přibude v panelu Chůze.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Failures&lt;/b&gt;: mark modules stuck, limp or weak; evaluate every combination of at most K stuck modules into the failure map; train for the current failures.</source>
        <translation>&lt;b&gt;Poruchy&lt;/b&gt;: označte moduly jako zaseknuté, bez síly nebo slabé; vyhodnoťte každou kombinaci nejvýše K zaseknutých modulů do mapy poruch; trénujte pro aktuální poruchy.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Gaits&lt;/b&gt;: the project&apos;s gaits and their parameters; the selected one plays in the 3D view and is the one pushed to a robot.</source>
        <translation>&lt;b&gt;Chůze&lt;/b&gt;: chůze projektu a jejich parametry; vybraná se přehrává ve 3D pohledu a nahrává se do robota.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Hardware&lt;/b&gt;: connect to a robot, push the selected gait, start, stop, emergency-stop (Esc) and compare its telemetry with the simulation.</source>
        <translation>&lt;b&gt;Hardware&lt;/b&gt;: připojte robota, nahrajte vybranou chůzi, spusťte, zastavte, nouzově zastavte (Esc) a porovnejte jeho telemetrii se simulací.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Progress&lt;/b&gt;: best and mean fitness of every run by true evaluations.</source>
        <translation>&lt;b&gt;Průběh&lt;/b&gt;: nejlepší a průměrná fitness každého běhu podle skutečných vyhodnocení.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Signals&lt;/b&gt;: each module&apos;s target and actual hinge angle over time, with their spectra and the highest frequency the hinge can follow.</source>
        <translation>&lt;b&gt;Signály&lt;/b&gt;: cílový a skutečný úhel kloubu každého modulu v čase, s jejich spektry a nejvyšší frekvencí, kterou kloub zvládne sledovat.</translation>
    </message>
    <message>
        <source>&lt;b&gt;3D view&lt;/b&gt;: the robot in the physics simulation. Drag to orbit, wheel to zoom, Space to play; M shows its trail and the distance, heading and fitness read-outs; Ctrl+click or right-click a module to fail it.</source>
        <translation>&lt;b&gt;3D pohled&lt;/b&gt;: robot ve fyzikální simulaci. Tažením otáčíte, kolečkem přibližujete, mezerníkem spouštíte; M zobrazí stopu a údaje o vzdálenosti, směru a fitness; Ctrl+klik nebo pravé tlačítko na modulu ho porouchá.</translation>
    </message>
    <message>
        <source>A ready MuJoCo model (free root, ground, actuators), as loco export mjcf writes it</source>
        <translation>Hotový model pro MuJoCo (volný kořen, podlaha, pohony), jak jej zapisuje loco export mjcf</translation>
    </message>
    <message>
        <source>Robot as &amp;MuJoCo Model…</source>
        <translation>Robot jako model &amp;MuJoCo…</translation>
    </message>
    <message>
        <source>Undo %1 (Ctrl+Z)</source>
        <translation>Zpět: %1 (Ctrl+Z)</translation>
    </message>
    <message>
        <source>Redo %1 (Ctrl+Shift+Z)</source>
        <translation>Znovu: %1 (Ctrl+Shift+Z)</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Zpět</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Znovu</translation>
    </message>
    <message>
        <source>&lt;p&gt;LocoStudio is free software: you may redistribute and modify it under the GNU General Public License, version 3 or (at your option) any later version (GPL-3.0-or-later; it links QCustomPlot, which is under that licence). It comes with no warranty. The licence text is in the file LICENSE; see &lt;a href=&quot;https://www.gnu.org/licenses/&quot;&gt;gnu.org/licenses&lt;/a&gt;.&lt;/p&gt;</source>
        <translation>&lt;p&gt;LocoStudio je svobodný software: smíte jej šířit a upravovat podle GNU General Public License, verze 3 nebo (podle své volby) kterékoli pozdější (GPL-3.0-or-later; program používá knihovnu QCustomPlot, která je pod touto licencí). Je poskytován bez jakékoli záruky. Text licence je v souboru LICENSE; viz &lt;a href=&quot;https://www.gnu.org/licenses/&quot;&gt;gnu.org/licenses&lt;/a&gt;.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&amp;Refine on robot…</source>
        <translation>&amp;Doladit na robotu…</translation>
    </message>
    <message>
        <source>Select a gait of this robot to refine it on the robot.</source>
        <translation>Vyberte chůzi tohoto robota, kterou chcete doladit na robotu.</translation>
    </message>
    <message>
        <source>Suggest shapes…</source>
        <translation>Navrhnout tvary…</translation>
    </message>
    <message>
        <source>Search robot shapes and their gaits together, with failures in the score if you like; double-click a suggestion to open it in a new window</source>
        <translation>Hledat tvary robota spolu s jejich chůzí, podle přání i s poruchami ve skóre; dvojklikem otevřete návrh v novém okně</translation>
    </message>
    <message>
        <source>Opened %1 in a new window</source>
        <translation>%1 otevřen v novém okně</translation>
    </message>
</context>
<context>
    <name>loco::MethodForm</name>
    <message>
        <source>Method settings</source>
        <translation>Nastavení metody</translation>
    </message>
    <message>
        <source>&amp;Particles:</source>
        <translation>Čás&amp;tice:</translation>
    </message>
    <message>
        <source>Offspring &amp;λ:</source>
        <translation>Potomci &amp;λ:</translation>
    </message>
    <message>
        <source>&amp;Population:</source>
        <translation>&amp;Populace:</translation>
    </message>
    <message>
        <source>4 + ⌊3 ln n⌋</source>
        <translation>4 + ⌊3 ln n⌋</translation>
    </message>
    <message>
        <source>Candidates evaluated per iteration (thesis: 20 particles, 150 individuals; CMA-ES: 4 + ⌊3 ln n⌋ for n parameters)</source>
        <translation>Kandidáti hodnocení v každé iteraci (práce: 20 částic, 150 jedinců; CMA-ES: 4 + ⌊3 ln n⌋ pro n parametrů)</translation>
    </message>
    <message>
        <source>c&amp;1 (own best):</source>
        <translation>c&amp;1 (vlastní nejlepší):</translation>
    </message>
    <message>
        <source>PSO: acceleration toward the particle&apos;s own best position (thesis: 2)</source>
        <translation>PSO: zrychlení k vlastní nejlepší poloze částice (práce: 2)</translation>
    </message>
    <message>
        <source>c&amp;2 (neighbours&apos; best):</source>
        <translation>c&amp;2 (nejlepší sousedů):</translation>
    </message>
    <message>
        <source>PSO: acceleration toward the best position in the particle&apos;s neighbourhood (thesis: 2)</source>
        <translation>PSO: zrychlení k nejlepší poloze v okolí částice (práce: 2)</translation>
    </message>
    <message>
        <source>&amp;Inertia w:</source>
        <translation>&amp;Setrvačnost w:</translation>
    </message>
    <message>
        <source>PSO: share of the velocity kept from one iteration to the next (thesis: 1)</source>
        <translation>PSO: podíl rychlosti zachovaný z jedné iterace do další (práce: 1)</translation>
    </message>
    <message>
        <source>Maximal &amp;speed v_max:</source>
        <translation>Maximální &amp;rychlost v_max:</translation>
    </message>
    <message>
        <source>PSO: largest step per iteration, a fraction of each parameter&apos;s range (thesis: 0.2)</source>
        <translation>PSO: největší krok za iteraci, podíl rozsahu každého parametru (práce: 0,2)</translation>
    </message>
    <message>
        <source>M&amp;utation rate:</source>
        <translation>Míra m&amp;utace:</translation>
    </message>
    <message>
        <source>GA: probability that a gene is replaced by a random value (thesis: 0.05)</source>
        <translation>GA: pravděpodobnost, že gen nahradí náhodná hodnota (práce: 0,05)</translation>
    </message>
    <message>
        <source>&amp;Kept share:</source>
        <translation>Pone&amp;chaný podíl:</translation>
    </message>
    <message>
        <source>GA: share of the population kept each generation, 1 − generation gap (thesis: 0.4)</source>
        <translation>GA: podíl populace ponechaný v každé generaci, 1 − mezera generací (práce: 0,4)</translation>
    </message>
    <message>
        <source>Initial step &amp;σ0:</source>
        <translation>Počáteční krok &amp;σ0:</translation>
    </message>
    <message>
        <source>CMA-ES: first step size, a fraction of each parameter&apos;s range (0.3; 0.2 around a travelling-wave start)</source>
        <translation>CMA-ES: první velikost kroku, podíl rozsahu každého parametru (0,3; 0,2 kolem startu z postupné vlny)</translation>
    </message>
    <message>
        <source>Hybrid: five PSO runs of 20 iterations, then a GA seeded with their best, each with the thesis&apos;s settings.</source>
        <translation>Hybrid: pět běhů PSO po 20 iteracích, pak GA zasetý jejich nejlepšími, vše s nastavením z práce.</translation>
    </message>
    <message>
        <source>Thesis values</source>
        <translation>Hodnoty z práce</translation>
    </message>
    <message>
        <source>Forget the edits above: every field shows and uses the method&apos;s default again</source>
        <translation>Zapomenout úpravy výše: každé pole znovu ukazuje a používá výchozí hodnotu metody</translation>
    </message>
</context>
<context>
    <name>loco::OptimizationForm</name>
    <message>
        <source>Robot:</source>
        <translation>Robot:</translation>
    </message>
    <message>
        <source>&amp;CPG:</source>
        <translation>&amp;CPG:</translation>
    </message>
    <message>
        <source>&amp;Method:</source>
        <translation>&amp;Metoda:</translation>
    </message>
    <message>
        <source>&amp;Task:</source>
        <translation>Ú&amp;loha:</translation>
    </message>
    <message>
        <source>&amp;Budget:</source>
        <translation>&amp;Rozpočet:</translation>
    </message>
    <message>
        <source>&amp;Evaluation time:</source>
        <translation>Doba &amp;vyhodnocení:</translation>
    </message>
    <message>
        <source>S&amp;eed:</source>
        <translation>S&amp;emínko:</translation>
    </message>
    <message>
        <source>T&amp;hreads:</source>
        <translation>Vlák&amp;na:</translation>
    </message>
    <message>
        <source>&amp;Reliability threshold r_min:</source>
        <translation>Prá&amp;h spolehlivosti r_min:</translation>
    </message>
    <message>
        <source>True evaluation share &amp;P&apos;_E:</source>
        <translation>Podíl skutečných vyhodnocení &amp;P&apos;_E:</translation>
    </message>
    <message>
        <source>&amp;Failure training:</source>
        <translation>&amp;Trénink s poruchami:</translation>
    </message>
    <message>
        <source>&amp;Aggregate:</source>
        <translation>&amp;Agregace:</translation>
    </message>
    <message>
        <source>Check&amp;point file:</source>
        <translation>Soubor &amp;kontrolního bodu:</translation>
    </message>
    <message>
        <source>Sine</source>
        <translation>Sinus</translation>
    </message>
    <message>
        <source>Nonlinear oscillator</source>
        <translation>Nelineární oscilátor</translation>
    </message>
    <message>
        <source>Nonlinear with feedback</source>
        <translation>Nelineární se zpětnou vazbou</translation>
    </message>
    <message>
        <source>The central pattern generator whose parameters are tuned</source>
        <translation>Centrální generátor vzorů, jehož parametry se ladí</translation>
    </message>
    <message>
        <source>PSO</source>
        <translation>PSO</translation>
    </message>
    <message>
        <source>FE-PSO (fitness estimation)</source>
        <translation>FE-PSO (odhad fitness)</translation>
    </message>
    <message>
        <source>GA (UNDX)</source>
        <translation>GA (UNDX)</translation>
    </message>
    <message>
        <source>FE-GA (fitness estimation)</source>
        <translation>FE-GA (odhad fitness)</translation>
    </message>
    <message>
        <source>CMA-ES</source>
        <translation>CMA-ES</translation>
    </message>
    <message>
        <source>Hybrid PSO → GA</source>
        <translation>Hybridní PSO → GA</translation>
    </message>
    <message>
        <source>Move forward</source>
        <translation>Pohyb vpřed</translation>
    </message>
    <message>
        <source>Move backward</source>
        <translation>Pohyb vzad</translation>
    </message>
    <message>
        <source>Rotate left</source>
        <translation>Otáčení vlevo</translation>
    </message>
    <message>
        <source>Rotate right</source>
        <translation>Otáčení vpravo</translation>
    </message>
    <message>
        <source>iterations</source>
        <translation>iterací</translation>
    </message>
    <message>
        <source>true evaluations</source>
        <translation>skutečných vyhodnocení</translation>
    </message>
    <message>
        <source>Iterations to run</source>
        <translation>Počet iterací, které se mají provést</translation>
    </message>
    <message>
        <source>Run until this many simulations (true evaluations) have been spent</source>
        <translation>Běžet, dokud se nespotřebuje tolik simulací (skutečných vyhodnocení)</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Simulated seconds per evaluation</source>
        <translation>Simulované sekundy na jedno vyhodnocení</translation>
    </message>
    <message>
        <source>Same seed and settings give the same result, whatever the thread count</source>
        <translation>Stejné semínko a nastavení dávají stejný výsledek bez ohledu na počet vláken</translation>
    </message>
    <message>
        <source>All cores</source>
        <translation>Všechna jádra</translation>
    </message>
    <message>
        <source>Simulations run in parallel on this many threads</source>
        <translation>Simulace běží paralelně v tolika vláknech</translation>
    </message>
    <message>
        <source>FE-PSO / FE-GA: estimates less reliable than this are evaluated truly (default: thesis Table 4.1 for this robot and CPG)</source>
        <translation>FE-PSO / FE-GA: odhady méně spolehlivé než tato hodnota se vyhodnotí skutečně (výchozí: tabulka 4.1 diplomové práce pro tohoto robota a CPG)</translation>
    </message>
    <message>
        <source>FE-PSO / FE-GA: share of candidates evaluated truly regardless (thesis: 0.6)</source>
        <translation>FE-PSO / FE-GA: podíl kandidátů, které se skutečně vyhodnotí v každém případě (diplomová práce: 0,6)</translation>
    </message>
    <message>
        <source>none: the healthy robot; all:K every combination of at most K stuck modules; random:K:N N of them drawn each iteration; worst:K:N the N worst for the current best</source>
        <translation>none: zdravý robot; all:K každá kombinace nejvýše K zaseknutých modulů; random:K:N N z nich losovaných v každé iteraci; worst:K:N N nejhorších pro aktuálně nejlepšího kandidáta</translation>
    </message>
    <message>
        <source>Sum (thesis)</source>
        <translation>Součet (diplomová práce)</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>Průměr</translation>
    </message>
    <message>
        <source>Worst scenario</source>
        <translation>Nejhorší scénář</translation>
    </message>
    <message>
        <source>How a candidate&apos;s fitness is combined over the training scenarios</source>
        <translation>Jak se fitness kandidáta skládá přes trénovací scénáře</translation>
    </message>
    <message>
        <source>Use mode</source>
        <translation>Použít režim</translation>
    </message>
    <message>
        <source>Forget the failure panel&apos;s scenarios and train with the mode above</source>
        <translation>Zahodit scénáře z panelu poruch a trénovat v režimu nastaveném výše</translation>
    </message>
    <message>
        <source>none</source>
        <translation>žádný</translation>
    </message>
    <message>
        <source>Save the whole state here after every iteration, to continue after a pause or a crash</source>
        <translation>Po každé iteraci sem uložit celý stav, aby bylo možné pokračovat po pauze nebo pádu</translation>
    </message>
    <message>
        <source>Choose the checkpoint file</source>
        <translation>Vybrat soubor kontrolního bodu</translation>
    </message>
    <message>
        <source>Checkpoint file</source>
        <translation>Soubor kontrolního bodu</translation>
    </message>
    <message>
        <source>Checkpoints (*.ckpt);;All files (*)</source>
        <translation>Kontrolní body (*.ckpt);;Všechny soubory (*)</translation>
    </message>
    <message>
        <source>Nonlinear, two-sided output</source>
        <translation>Nelineární, oboustranný výstup</translation>
    </message>
    <message>
        <source>Start &amp;from:</source>
        <translation>Začít &amp;od:</translation>
    </message>
    <message>
        <source>The optimization method, with the thesis&apos;s settings; CMA-ES is the default (docs/gaits.md)</source>
        <translation>Optimalizační metoda s nastavením z diplomové práce; výchozí je CMA-ES (docs/gaits.md)</translation>
    </message>
    <message>
        <source>Travelling waves (best of 12)</source>
        <translation>Postupné vlny (nejlepší z 12)</translation>
    </message>
    <message>
        <source>Centre of the parameter box</source>
        <translation>Střed prostoru parametrů</translation>
    </message>
    <message>
        <source>CMA-ES: search from the best of twelve travelling waves along the robot, or from the middle of every parameter&apos;s range</source>
        <translation>CMA-ES: hledat od nejlepší z dvanácti postupných vln podél robota, nebo od středu rozsahu každého parametru</translation>
    </message>
    <message>
        <source>Sine CPG: modules that mirror each other across the robot&apos;s long axis get one frequency and amplitude, their phases one common offset; fewer parameters to search</source>
        <translation>Sinusový CPG: moduly, které se zrcadlí podél podélné osy robota, dostanou jednu frekvenci a amplitudu a jejich fáze jeden společný posun; méně parametrů k hledání</translation>
    </message>
    <message>
        <source>minutes</source>
        <translation>minut</translation>
    </message>
    <message>
        <source>Run for about this many minutes of wall-clock time; the result records the iterations reached</source>
        <translation>Běžet přibližně tolik minut skutečného času; výsledek zaznamená dosažené iterace</translation>
    </message>
    <message>
        <source>Mirrored modules share f and A</source>
        <translation>Zrcadlové moduly sdílejí f a A</translation>
    </message>
    <message>
        <source>healthy</source>
        <translation>zdravý</translation>
    </message>
    <message numerus="yes">
        <source>Training on %n scenario(s) from the failure panel: %1</source>
        <translation>
            <numerusform>Trénink na %n scénáři z panelu poruch: %1</numerusform>
            <numerusform>Trénink na %n scénářích z panelu poruch: %1</numerusform>
            <numerusform>Trénink na %n scénářích z panelu poruch: %1</numerusform>
        </translation>
    </message>
    <message>
        <source>Re&amp;peats:</source>
        <translation>O&amp;pakování:</translation>
    </message>
    <message>
        <source>1 (one run)</source>
        <translation>1 (jeden běh)</translation>
    </message>
    <message>
        <source> runs</source>
        <translation> běhů</translation>
    </message>
    <message>
        <source>Run these settings with seeds S, S+1, … one after another; the progress plot shows their median and quartile band, and the best run&apos;s gait is added</source>
        <translation>Spustit toto nastavení se semínky S, S+1, … jedno po druhém; graf průběhu ukáže jejich medián a pás kvartilů a přidá se chůze nejlepšího běhu</translation>
    </message>
</context>
<context>
    <name>loco::OptimizationJob</name>
    <message>
        <source>Cannot set up the optimization: %1</source>
        <translation>Optimalizaci nelze nastavit: %1</translation>
    </message>
    <message>
        <source>The optimization has already started.</source>
        <translation>Optimalizace již byla spuštěna.</translation>
    </message>
    <message>
        <source>The optimization failed: %1</source>
        <translation>Optimalizace selhala: %1</translation>
    </message>
</context>
<context>
    <name>loco::OptimizerPanel</name>
    <message>
        <source>No project</source>
        <translation>Žádný projekt</translation>
    </message>
    <message numerus="yes">
        <source>%1 — %n module(s)</source>
        <translation>
            <numerusform>%1 — %n modul</numerusform>
            <numerusform>%1 — %n moduly</numerusform>
            <numerusform>%1 — %n modulů</numerusform>
        </translation>
    </message>
    <message>
        <source>untitled</source>
        <translation>bez názvu</translation>
    </message>
    <message>
        <source>not a valid robot</source>
        <translation>neplatný robot</translation>
    </message>
    <message>
        <source>there is no project</source>
        <translation>není otevřen žádný projekt</translation>
    </message>
    <message>
        <source>the robot is not valid</source>
        <translation>robot není platný</translation>
    </message>
    <message>
        <source>the robot is not valid: %1</source>
        <translation>robot není platný: %1</translation>
    </message>
    <message>
        <source>Cannot start: %1</source>
        <translation>Nelze spustit: %1</translation>
    </message>
    <message>
        <source>A run is in progress</source>
        <translation>Probíhá běh</translation>
    </message>
    <message>
        <source>Optimize the robot&apos;s gait with these settings</source>
        <translation>Optimalizovat chůzi robota s tímto nastavením</translation>
    </message>
    <message>
        <source>Cannot continue: %1</source>
        <translation>Nelze pokračovat: %1</translation>
    </message>
    <message>
        <source>Continue a run saved in a checkpoint file, for this robot</source>
        <translation>Pokračovat v běhu uloženém v souboru kontrolního bodu pro tohoto robota</translation>
    </message>
    <message>
        <source>Cannot start: the robot is not valid.</source>
        <translation>Nelze spustit: robot není platný.</translation>
    </message>
    <message>
        <source>Pausing after this iteration…</source>
        <translation>Pozastavení po této iteraci…</translation>
    </message>
    <message>
        <source>Paused after iteration %1.</source>
        <translation>Pozastaveno po iteraci %1.</translation>
    </message>
    <message>
        <source>Paused after iteration %1; saved in %2.</source>
        <translation>Pozastaveno po iteraci %1; uloženo do %2.</translation>
    </message>
    <message>
        <source>Stopping after this iteration…</source>
        <translation>Zastavení po této iteraci…</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>Spouštění…</translation>
    </message>
    <message>
        <source>Running %1…</source>
        <translation>Běží %1…</translation>
    </message>
    <message>
        <source>Continuing %1 from iteration %2…</source>
        <translation>Pokračování %1 od iterace %2…</translation>
    </message>
    <message>
        <source>Stopped before the first iteration.</source>
        <translation>Zastaveno před první iterací.</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Hotovo</translation>
    </message>
    <message>
        <source>Stopped at iteration %1</source>
        <translation>Zastaveno v iteraci %1</translation>
    </message>
    <message>
        <source>Continue from checkpoint</source>
        <translation>Pokračovat z kontrolního bodu</translation>
    </message>
    <message>
        <source>Checkpoints (*.ckpt);;All files (*)</source>
        <translation>Kontrolní body (*.ckpt);;Všechny soubory (*)</translation>
    </message>
    <message>
        <source>%1, seeds %2 – %3</source>
        <translation>%1, semínka %2 – %3</translation>
    </message>
    <message>
        <source>%1 seed %2</source>
        <translation>%1 semínko %2</translation>
    </message>
    <message>
        <source>Running %1: run %2 of %3 (seed %4)…</source>
        <translation>Běží %1: běh %2 z %3 (semínko %4)…</translation>
    </message>
    <message numerus="yes">
        <source>Done: %n run(s)</source>
        <translation>
            <numerusform>Hotovo: %n běh</numerusform>
            <numerusform>Hotovo: %n běhy</numerusform>
            <numerusform>Hotovo: %n běhů</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Stopped after %n run(s)</source>
        <translation>
            <numerusform>Zastaveno po %n běhu</numerusform>
            <numerusform>Zastaveno po %n bězích</numerusform>
            <numerusform>Zastaveno po %n bězích</numerusform>
        </translation>
    </message>
    <message>
        <source>Change the optimizer settings</source>
        <translation>Změnit nastavení optimalizace</translation>
    </message>
    <message>
        <source>Train for the failure scenarios</source>
        <translation>Trénovat na scénářích poruch</translation>
    </message>
    <message>
        <source>Add run “%1”</source>
        <translation>Přidat běh „%1“</translation>
    </message>
    <message>
        <source>Continue the repeats of “%1” where they were stopped; the best run&apos;s gait takes the place of the one the stop added</source>
        <translation>Navázat na opakování „%1“ tam, kde byla zastavena; chůze nejlepšího běhu nahradí tu, kterou přidalo zastavení</translation>
    </message>
    <message>
        <source>Continue “%1” from iteration %2 with the budget set above; its gait takes the place of the one the stop added</source>
        <translation>Navázat na „%1“ od iterace %2 s rozpočtem nastaveným výše; jeho chůze nahradí tu, kterou přidalo zastavení</translation>
    </message>
    <message>
        <source>Nothing to continue: a stopped run can be continued until another run starts or another project is opened</source>
        <translation>Není na co navázat: na zastavený běh lze navázat, dokud nezačne jiný běh nebo se neotevře jiný projekt</translation>
    </message>
    <message>
        <source>Cannot continue “%1”: the robot has changed since it was stopped</source>
        <translation>Na „%1“ nelze navázat: robot se od zastavení změnil</translation>
    </message>
    <message>
        <source>Continue the stopped run</source>
        <translation>Navázat na zastavený běh</translation>
    </message>
    <message>
        <source>Update run “%1”</source>
        <translation>Aktualizovat běh „%1“</translation>
    </message>
</context>
<context>
    <name>loco::OrganismEditor</name>
    <message>
        <source>line %1, column %2: %3</source>
        <translation>řádek %1, sloupec %2: %3</translation>
    </message>
    <message>
        <source>No document.</source>
        <translation>Žádný dokument.</translation>
    </message>
    <message>
        <source>Empty grid: click a cell to place a module.</source>
        <translation>Prázdná mřížka: kliknutím na buňku umístíte modul.</translation>
    </message>
    <message>
        <source>Not a valid robot yet (it can still be saved as a draft):</source>
        <translation>Robot zatím není platný (lze jej však uložit jako koncept):</translation>
    </message>
    <message>
        <source>Problems in the file, loaded as a draft:</source>
        <translation>Problémy v souboru, načteno jako koncept:</translation>
    </message>
    <message>
        <source>Organism editor</source>
        <translation>Editor organismu</translation>
    </message>
    <message>
        <source>Validation messages</source>
        <translation>Zprávy z kontroly</translation>
    </message>
    <message>
        <source>Editor status</source>
        <translation>Stav editoru</translation>
    </message>
    <message>
        <source>Cannot place a module there: an organism spans at most %1×%2 cells.</source>
        <translation>Sem nelze umístit modul: organismus zabírá nejvýše %1×%2 buněk.</translation>
    </message>
    <message>
        <source>Place module</source>
        <translation>Umístit modul</translation>
    </message>
    <message>
        <source>Change module</source>
        <translation>Změnit modul</translation>
    </message>
    <message>
        <source>Draw modules</source>
        <translation>Nakreslit moduly</translation>
    </message>
    <message>
        <source>Remove module</source>
        <translation>Odstranit modul</translation>
    </message>
    <message>
        <source>Erase modules</source>
        <translation>Smazat moduly</translation>
    </message>
    <message>
        <source>Swap pitch and yaw</source>
        <translation>Prohodit klopení a zatáčení</translation>
    </message>
    <message>
        <source>Rotate module</source>
        <translation>Otočit modul</translation>
    </message>
    <message>
        <source>Module %1: %2</source>
        <translation>Modul %1: %2</translation>
    </message>
    <message>
        <source>Not connected to the largest part of the organism.</source>
        <translation>Není připojen k největší části organismu.</translation>
    </message>
    <message>
        <source>Failure: %1</source>
        <translation>Porucha: %1</translation>
    </message>
    <message>
        <source>The file has a problem here (see the messages under the grid).</source>
        <translation>Zde je v souboru problém (viz zprávy pod mřížkou).</translation>
    </message>
    <message>
        <source>Modules renumbered (they count in reading order): %1. Failures moved with their modules.</source>
        <translation>Moduly přečíslovány (číslují se v pořadí čtení): %1. Poruchy se přesunuly se svými moduly.</translation>
    </message>
    <message>
        <source>Modules renumbered (they count in reading order): %1.</source>
        <translation>Moduly přečíslovány (číslují se v pořadí čtení): %1.</translation>
    </message>
    <message numerus="yes">
        <source>Valid robot: %n module(s) in %1×%2 cells.</source>
        <translation>
            <numerusform>Platný robot: %n modul na ploše %1×%2 buněk.</numerusform>
            <numerusform>Platný robot: %n moduly na ploše %1×%2 buněk.</numerusform>
            <numerusform>Platný robot: %n modulů na ploše %1×%2 buněk.</numerusform>
        </translation>
    </message>
    <message>
        <source>The selected gait “%1” was made for another shape; the 3D view plays “%2” until that shape is back.</source>
        <translation>Vybraná chůze „%1“ byla vytvořena pro jiný tvar; 3D pohled přehrává „%2“, dokud se tento tvar nevrátí.</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more</source>
        <translation>
            <numerusform>… a %n další</numerusform>
            <numerusform>… a %n další</numerusform>
            <numerusform>… a %n dalších</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Cannot place a module: an organism has at most %n module(s).</source>
        <translation>
            <numerusform>Modul nelze umístit: organismus může mít nejvýše %n modul.</numerusform>
            <numerusform>Modul nelze umístit: organismus může mít nejvýše %n moduly.</numerusform>
            <numerusform>Modul nelze umístit: organismus může mít nejvýše %n modulů.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>loco::OrientationPalette</name>
    <message>
        <source>head east</source>
        <translation>hlava na východ</translation>
    </message>
    <message>
        <source>head north</source>
        <translation>hlava na sever</translation>
    </message>
    <message>
        <source>head west</source>
        <translation>hlava na západ</translation>
    </message>
    <message>
        <source>head south</source>
        <translation>hlava na jih</translation>
    </message>
    <message>
        <source>pitch, %1 (%2)</source>
        <translation>klopení, %1 (%2)</translation>
    </message>
    <message>
        <source>yaw, %1 (%2)</source>
        <translation>zatáčení, %1 (%2)</translation>
    </message>
    <message>
        <source>The hinge axis is %1 (up): the module bends in the ground plane; a positive angle turns the head half counter-clockwise seen from above.</source>
        <translation>Osa kloubu je %1 (nahoru): modul se ohýbá v rovině země; kladný úhel otáčí hlavovou polovinu při pohledu shora proti směru hodinových ručiček.</translation>
    </message>
    <message>
        <source>The hinge axis is %1: the module bends in the %2 plane; a positive angle lifts the head half.</source>
        <translation>Osa kloubu je %1: modul se ohýbá v rovině %2; kladný úhel zvedá hlavovou polovinu.</translation>
    </message>
    <message>
        <source>Brush:</source>
        <translation>Štětec:</translation>
    </message>
    <message>
        <source>Module orientation palette</source>
        <translation>Paleta orientací modulu</translation>
    </message>
    <message>
        <source>Brush: %1</source>
        <translation>Štětec: %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2&lt;br&gt;The head half carries the docking face the arrow points at.&lt;br&gt;Shortcut: &lt;b&gt;%3&lt;/b&gt; (R rotates the module under the cursor, Shift+R swaps pitch and yaw)</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2&lt;br&gt;Hlavová polovina nese spojovací stěnu, na kterou ukazuje šipka.&lt;br&gt;Zkratka: &lt;b&gt;%3&lt;/b&gt; (R otočí modul pod kurzorem, Shift+R prohodí klopení a zatáčení)</translation>
    </message>
    <message>
        <source>Erase</source>
        <translation>Smazat</translation>
    </message>
    <message>
        <source>Eraser</source>
        <translation>Guma</translation>
    </message>
    <message>
        <source>&lt;b&gt;Eraser&lt;/b&gt;&lt;br&gt;Click or drag to remove modules. A right click erases with any brush; Delete removes the module under the cursor.&lt;br&gt;Shortcut: &lt;b&gt;0&lt;/b&gt;</source>
        <translation>&lt;b&gt;Guma&lt;/b&gt;&lt;br&gt;Kliknutím nebo tažením odstraníte moduly. Pravé kliknutí maže s jakýmkoli štětcem; Delete odstraní modul pod kurzorem.&lt;br&gt;Zkratka: &lt;b&gt;0&lt;/b&gt;</translation>
    </message>
</context>
<context>
    <name>loco::ParameterEditor</name>
    <message>
        <source>%1 = %2 refused: outside [%3, %4].</source>
        <translation>%1 = %2 odmítnuto: mimo [%3, %4].</translation>
    </message>
    <message>
        <source>%1: &apos;%2&apos; is not a number.</source>
        <translation>%1: „%2“ není číslo.</translation>
    </message>
    <message>
        <source>%1 (edited)</source>
        <translation>%1 (upraveno)</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Parametr</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Hodnota</translation>
    </message>
    <message>
        <source>Lower</source>
        <translation>Dolní mez</translation>
    </message>
    <message>
        <source>Upper</source>
        <translation>Horní mez</translation>
    </message>
    <message>
        <source>No gait selected.</source>
        <translation>Není vybrána žádná chůze.</translation>
    </message>
    <message>
        <source>This gait&apos;s parameters cannot be shown.</source>
        <translation>Parametry této chůze nelze zobrazit.</translation>
    </message>
    <message>
        <source>%1 — %2 CPG, parameters: %3</source>
        <translation>%1 — CPG %2, parametry: %3</translation>
    </message>
    <message>
        <source>Apply as new gait</source>
        <translation>Použít jako novou chůzi</translation>
    </message>
    <message>
        <source>Add the edited parameters as a new gait and select it; the original stays.</source>
        <translation>Přidat upravené parametry jako novou chůzi a vybrat ji; původní zůstane zachována.</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>Vrátit zpět</translation>
    </message>
    <message>
        <source>Add gait “%1”</source>
        <translation>Přidat chůzi „%1“</translation>
    </message>
</context>
<context>
    <name>loco::PhysicsCalibration</name>
    <message>
        <source>Apply the calibration of %1</source>
        <translation>Použít kalibraci robotu %1</translation>
    </message>
</context>
<context>
    <name>loco::PhysicsForm</name>
    <message>
        <source>Physics and fitness</source>
        <translation>Fyzika a fitness</translation>
    </message>
    <message>
        <source>Calibrated on robot %1, %2</source>
        <translation>Kalibrováno na robotu %1, %2</translation>
    </message>
    <message>
        <source>&amp;Friction:</source>
        <translation>&amp;Tření:</translation>
    </message>
    <message>
        <source>Coulomb friction coefficient between modules and the ground (default 1)</source>
        <translation>Coulombův součinitel tření mezi moduly a zemí (výchozí 1)</translation>
    </message>
    <message>
        <source>Motor &amp;torque limit:</source>
        <translation>Mez &amp;točivého momentu motoru:</translation>
    </message>
    <message>
        <source> N·m</source>
        <translation> N·m</translation>
    </message>
    <message>
        <source>The most torque a hinge motor gives (default 16 N·m: holds five modules straight out)</source>
        <translation>Největší moment, který motor kloubu vyvine (výchozí 16 N·m: udrží pět modulů vodorovně)</translation>
    </message>
    <message>
        <source>Motor &amp;gain:</source>
        <translation>&amp;Zesílení motoru:</translation>
    </message>
    <message>
        <source> 1/s</source>
        <translation> 1/s</translation>
    </message>
    <message>
        <source>Hinge speed per radian of angle error (default 5)</source>
        <translation>Rychlost kloubu na radián odchylky úhlu (výchozí 5)</translation>
    </message>
    <message>
        <source>Time &amp;step:</source>
        <translation>Časový &amp;krok:</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Physics and CPG step (default 0.01 s); fitness is compared only at equal steps</source>
        <translation>Krok fyziky a CPG (výchozí 0,01 s); fitness se porovnává jen při stejném kroku</translation>
    </message>
    <message>
        <source>Distance weight &amp;a:</source>
        <translation>Váha vzdálenosti &amp;a:</translation>
    </message>
    <message>
        <source>Eq. 4.1: a rewards each module length moved (thesis: 1)</source>
        <translation>Rov. 4.1: a odměňuje každou ujetou délku modulu (diplomová práce: 1)</translation>
    </message>
    <message>
        <source>Heading weight &amp;b:</source>
        <translation>Váha směru &amp;b:</translation>
    </message>
    <message>
        <source>Eq. 4.1: b penalises each radian of heading change (thesis: 2)</source>
        <translation>Rov. 4.1: b penalizuje každý radián změny směru (diplomová práce: 2)</translation>
    </message>
    <message>
        <source>S&amp;olver:</source>
        <translation>Ř&amp;ešič:</translation>
    </message>
    <message>
        <source>Exact (dWorldStep)</source>
        <translation>Přesný (dWorldStep)</translation>
    </message>
    <message>
        <source>Fast, approximate (QuickStep)</source>
        <translation>Rychlý, přibližný (QuickStep)</translation>
    </message>
    <message>
        <source>Exact is the default. QuickStep runs robots with many ground contacts 2-5 times faster, but its gaits move differently and may not walk on the exact solver</source>
        <translation>Výchozí je přesný řešič. QuickStep simuluje roboty s mnoha body dotyku se zemí 2–5krát rychleji, jeho chůze se ale pohybují jinak a s přesným řešičem nemusí chodit</translation>
    </message>
    <message>
        <source>Ph&amp;ysics ranges:</source>
        <translation>Rozsahy f&amp;yziky:</translation>
    </message>
</context>
<context>
    <name>loco::PhysicsRangesRow</name>
    <message>
        <source>Load Physics Ranges</source>
        <translation>Načíst rozsahy fyziky</translation>
    </message>
    <message>
        <source>Physics ranges (*.json);;All files (*)</source>
        <translation>Rozsahy fyziky (*.json);;Všechny soubory (*)</translation>
    </message>
    <message>
        <source>Physics Ranges</source>
        <translation>Rozsahy fyziky</translation>
    </message>
    <message>
        <source>The ranges file cannot be used:
%1</source>
        <translation>Soubor rozsahů nelze použít:
%1</translation>
    </message>
    <message numerus="yes">
        <source>Every candidate runs under %n physics drawn from these ranges around the values above; its fitness is their mean or worst:
%1</source>
        <translation>
            <numerusform>Každý kandidát běží pod %n fyzikou vylosovanou z těchto rozsahů kolem hodnot výše; jeho fitness je jejich průměr, nebo nejhorší:
%1</numerusform>
            <numerusform>Každý kandidát běží pod %n fyzikami vylosovanými z těchto rozsahů kolem hodnot výše; jeho fitness je jejich průměr, nebo nejhorší:
%1</numerusform>
            <numerusform>Každý kandidát běží pod %n fyzikami vylosovanými z těchto rozsahů kolem hodnot výše; jeho fitness je jejich průměr, nebo nejhorší:
%1</numerusform>
        </translation>
    </message>
    <message>
        <source>none</source>
        <translation>žádné</translation>
    </message>
    <message>
        <source>Every candidate runs under the physics above alone</source>
        <translation>Každý kandidát běží jen s fyzikou nastavenou výše</translation>
    </message>
    <message>
        <source>Ranges…</source>
        <translation>Rozsahy…</translation>
    </message>
    <message>
        <source>Train across physics ranges: a robot that differs from the simulator</source>
        <translation>Trénovat napříč rozsahy fyziky: robot, který se liší od simulátoru</translation>
    </message>
    <message>
        <source>&amp;Load Ranges File…</source>
        <translation>&amp;Načíst soubor rozsahů…</translation>
    </message>
    <message>
        <source>&amp;Clear Ranges</source>
        <translation>&amp;Zrušit rozsahy</translation>
    </message>
    <message>
        <source>Physics drawn per run from the ranges (k)</source>
        <translation>Počet fyzik vylosovaných z rozsahů pro jeden běh (k)</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>průměr</translation>
    </message>
    <message>
        <source>worst</source>
        <translation>nejhorší</translation>
    </message>
    <message>
        <source>A candidate&apos;s fitness over the drawn physics: their mean or the worst</source>
        <translation>Fitness kandidáta přes vylosované fyziky: jejich průměr, nebo nejhorší</translation>
    </message>
</context>
<context>
    <name>loco::PlaybackBar</name>
    <message>
        <source>As fast as possible</source>
        <translation>Co nejrychleji</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Playback speed: simulated time per real time</source>
        <translation>Rychlost přehrávání: simulovaný čas na jednotku reálného času</translation>
    </message>
</context>
<context>
    <name>loco::ProgressPlot</name>
    <message>
        <source>Open history…</source>
        <translation>Otevřít historii…</translation>
    </message>
    <message>
        <source>Add a run from a history CSV (loco optimize --history) or a checkpoint file</source>
        <translation>Přidat běh z CSV s historií (loco optimize --history) nebo ze souboru kontrolního bodu</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Exportovat…</translation>
    </message>
    <message>
        <source>Save the plot as PNG, SVG or PDF</source>
        <translation>Uložit graf jako PNG, SVG nebo PDF</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Vymazat</translation>
    </message>
    <message>
        <source>Remove every run from the plot</source>
        <translation>Odebrat z grafu všechny běhy</translation>
    </message>
    <message>
        <source>Drag or wheel to zoom; double-click to fit again</source>
        <translation>Tažením nebo kolečkem přiblížíte; dvojklikem opět přizpůsobíte</translation>
    </message>
    <message>
        <source>history file %1</source>
        <translation>soubor historie %1</translation>
    </message>
    <message>
        <source>Open optimization history</source>
        <translation>Otevřít historii optimalizace</translation>
    </message>
    <message>
        <source>Histories and checkpoints (*.csv *.ckpt *.json);;All files (*)</source>
        <translation>Historie a kontrolní body (*.csv *.ckpt *.json);;Všechny soubory (*)</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>Exportovat graf</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation>Obrázek PNG (*.png);;Kresba SVG (*.svg);;Dokument PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Cannot export the plot to %1 (use .png, .svg or .pdf).</source>
        <translation>Graf nelze exportovat do %1 (použijte .png, .svg nebo .pdf).</translation>
    </message>
    <message>
        <source>iteration %1: %2</source>
        <translation>iterace %1: %2</translation>
    </message>
    <message>
        <source>Iteration · solid: true, dashed: estimated</source>
        <translation>Iterace · plná: skutečná, čárkovaná: odhadnutá</translation>
    </message>
    <message>
        <source>Evaluations</source>
        <translation>Vyhodnocení</translation>
    </message>
    <message>
        <source>%1: median and quartile band (runs: %2)</source>
        <translation>%1: medián a pás kvartilů (běhů: %2)</translation>
    </message>
    <message>
        <source>true evaluations %1: median %2, quartiles %3 – %4</source>
        <translation>skutečná vyhodnocení %1: medián %2, kvartily %3 – %4</translation>
    </message>
    <message>
        <source>true evaluations %1: %2</source>
        <translation>skutečná vyhodnocení %1: %2</translation>
    </message>
</context>
<context>
    <name>loco::RefineDialog</name>
    <message>
        <source>Robot address: %1</source>
        <translation>Adresa robota: %1</translation>
    </message>
    <message>
        <source>A robot on a serial line has no tracker beside its link: name the tracker.</source>
        <translation>Robot na sériové lince nemá sledovač vedle svého spojení: zadejte sledovač.</translation>
    </message>
    <message>
        <source>Tracker: %1</source>
        <translation>Sledovač: %1</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Připojuji se k %1…</translation>
    </message>
    <message>
        <source>%1 is robot “%2”; the gait “%3” was made for “%4”.</source>
        <translation>%1 je robot „%2“; chůze „%3“ byla vytvořena pro „%4“.</translation>
    </message>
    <message>
        <source>Put the robot on its start mark for trial %1.</source>
        <translation>Postavte robota na startovní značku pro pokus %1.</translation>
    </message>
    <message>
        <source>Trial %1 of %2: %3</source>
        <translation>Pokus %1 z %2: %3</translation>
    </message>
    <message>
        <source>Trial %1 of %2: fitness %3 (%4 m); best %5 in trial %6.</source>
        <translation>Pokus %1 z %2: fitness %3 (%4 m); nejlepší %5 v pokusu %6.</translation>
    </message>
    <message>
        <source>Stopped: %1</source>
        <translation>Zastaveno: %1</translation>
    </message>
    <message>
        <source>Stopped after %1 trials; Resume goes on with the next candidate.</source>
        <translation>Zastaveno po %1 pokusech; Pokračovat zkusí dalšího kandidáta.</translation>
    </message>
    <message>
        <source>Done: best fitness %1 in trial %2 (the start gait: %3).</source>
        <translation>Hotovo: nejlepší fitness %1 v pokusu %2 (výchozí chůze: %3).</translation>
    </message>
    <message>
        <source>%1 (refined)</source>
        <translation>%1 (doladěná)</translation>
    </message>
    <message>
        <source>Add refined gait “%1”</source>
        <translation>Přidat doladěnou chůzi „%1“</translation>
    </message>
    <message>
        <source>Refine “%1” on the robot</source>
        <translation>Doladit „%1“ na robotu</translation>
    </message>
    <message>
        <source>Robot:</source>
        <translation>Robot:</translation>
    </message>
    <message>
        <source>Tracker:</source>
        <translation>Sledovač:</translation>
    </message>
    <message>
        <source>Put back:</source>
        <translation>Vrácení:</translation>
    </message>
    <message>
        <source>Trials:</source>
        <translation>Pokusy:</translation>
    </message>
    <message>
        <source>Seconds per trial:</source>
        <translation>Sekund na pokus:</translation>
    </message>
    <message>
        <source>Method:</source>
        <translation>Metoda:</translation>
    </message>
    <message>
        <source>Parameters:</source>
        <translation>Parametry:</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>Semínko:</translation>
    </message>
    <message>
        <source>beside the robot&apos;s link (its port + 1)</source>
        <translation>vedle spojení s robotem (jeho port + 1)</translation>
    </message>
    <message>
        <source>by a reset request (robots started with --allow-reset)</source>
        <translation>požadavkem na reset (roboti spuštění s --allow-reset)</translation>
    </message>
    <message>
        <source>shared frequency, amplitude and phase per module</source>
        <translation>společná frekvence, amplituda a fáze každého modulu</translation>
    </message>
    <message>
        <source>every parameter</source>
        <translation>všechny parametry</translation>
    </message>
    <message>
        <source>Robot is back</source>
        <translation>Robot je zpět</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Spustit</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Zastavit</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Pokračovat</translation>
    </message>
    <message>
        <source>Add to project</source>
        <translation>Přidat do projektu</translation>
    </message>
    <message>
        <source>Trial 1 runs the gait as it is; each later trial a candidate. Every trial is recorded.</source>
        <translation>Pokus 1 spustí chůzi, jak je; každý další pokus kandidáta. Každý pokus se zaznamená.</translation>
    </message>
    <message>
        <source>Resume from a refinement record</source>
        <translation>Pokračovat podle záznamu doladění</translation>
    </message>
    <message>
        <source>Refinement records (*.jsonl)</source>
        <translation>Záznamy doladění (*.jsonl)</translation>
    </message>
    <message>
        <source>%1 is the record of another gait or method; it cannot go on from “%2”.</source>
        <translation>%1 je záznam jiné chůze nebo metody; od „%2“ v něm pokračovat nelze.</translation>
    </message>
    <message>
        <source>Resume from record…</source>
        <translation>Pokračovat podle záznamu…</translation>
    </message>
</context>
<context>
    <name>loco::RefinePlot</name>
    <message>
        <source>Trial fitness</source>
        <translation>Fitness pokusu</translation>
    </message>
    <message>
        <source>Best so far</source>
        <translation>Zatím nejlepší</translation>
    </message>
    <message>
        <source>Start gait</source>
        <translation>Výchozí chůze</translation>
    </message>
    <message>
        <source>Trial</source>
        <translation>Pokus</translation>
    </message>
    <message>
        <source>Fitness on the robot</source>
        <translation>Fitness na robotu</translation>
    </message>
</context>
<context>
    <name>loco::RobotDiagnosisView</name>
    <message>
        <source>Robot: module %1 stuck at %2 rad since %3 s</source>
        <translation>Robot: modul %1 zaseknutý na %2 rad od %3 s</translation>
    </message>
    <message>
        <source>Robot: module %1 limp since %2 s</source>
        <translation>Robot: modul %1 bez síly od %2 s</translation>
    </message>
    <message>
        <source>Robot: module %1 weak (%2 % of its torque left) since %3 s</source>
        <translation>Robot: modul %1 slabý (zbývá %2 % momentu) od %3 s</translation>
    </message>
    <message>
        <source>Robot: every module follows its commands (robot time %1 s).</source>
        <translation>Robot: každý modul sleduje své povely (čas robota %1 s).</translation>
    </message>
    <message>
        <source>Use the robot&apos;s diagnosis</source>
        <translation>Použít diagnózu robota</translation>
    </message>
    <message>
        <source>Make what the robot diagnosed the failures the view, the map and training play (one undo step).</source>
        <translation>Z diagnózy robota udělat poruchy, které přehrává pohled, mapa i trénink (jeden krok zpět).</translation>
    </message>
</context>
<context>
    <name>loco::RobotInfoView</name>
    <message>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <source>No robot connected.</source>
        <translation>Není připojen žádný robot.</translation>
    </message>
    <message>
        <source>Robot: %1
Firmware: %2
Modules: %3
Organism: %4 (%5)</source>
        <translation>Robot: %1
Firmware: %2
Moduly: %3
Organismus: %4 (%5)</translation>
    </message>
    <message>
        <source>Organism hash %1</source>
        <translation>Hash organismu %1</translation>
    </message>
    <message>
        <source>⚠ The document&apos;s robot is not valid; it cannot be compared.</source>
        <translation>⚠ Robot v dokumentu není platný; nelze jej porovnat.</translation>
    </message>
    <message>
        <source>✔ The robot matches the document&apos;s organism %1.</source>
        <translation>✔ Robot odpovídá organismu %1 v dokumentu.</translation>
    </message>
    <message>
        <source>⚠ Another organism: the robot is %1 (%2), the document is %3 (%4). Its gaits will not fit this robot.</source>
        <translation>⚠ Jiný organismus: robot je %1 (%2), dokument je %3 (%4). Chůze z dokumentu tomuto robotovi neodpovídají.</translation>
    </message>
    <message>
        <source>Robot state: %1</source>
        <translation>Stav robota: %1</translation>
    </message>
    <message>
        <source>, gait time %1 s</source>
        <translation>, čas chůze %1 s</translation>
    </message>
    <message>
        <source>stop command</source>
        <translation>příkaz k zastavení</translation>
    </message>
    <message>
        <source>no heartbeat from the studio</source>
        <translation>ze studia nepřichází heartbeat</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>nouzové zastavení</translation>
    </message>
    <message>
        <source>link lost</source>
        <translation>ztráta spojení</translation>
    </message>
    <message>
        <source>stream ended</source>
        <translation>konec streamu</translation>
    </message>
    <message>
        <source> (last stop: %1)</source>
        <translation> (poslední zastavení: %1)</translation>
    </message>
    <message>
        <source>, buffer %1, underruns %2</source>
        <translation>, vyrovnávací paměť %1, podtečení %2</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>nečinný</translation>
    </message>
    <message>
        <source>armed</source>
        <translation>připravený</translation>
    </message>
    <message>
        <source>running</source>
        <translation>běží</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>streamuje</translation>
    </message>
    <message>
        <source>stopping</source>
        <translation>zastavuje se</translation>
    </message>
    <message>
        <source>emergency-stopped</source>
        <translation>nouzově zastaven</translation>
    </message>
    <message>
        <source>unknown (%1)</source>
        <translation>neznámý (%1)</translation>
    </message>
    <message>
        <source>untitled</source>
        <translation>bez názvu</translation>
    </message>
</context>
<context>
    <name>loco::RobotResultButton</name>
    <message>
        <source>Record the robot&apos;s Δx %1 m for “%2”</source>
        <translation>Zapsat Δx robota %1 m pro „%2“</translation>
    </message>
    <message>
        <source>Robot&apos;s result</source>
        <translation>Výsledek robota</translation>
    </message>
    <message>
        <source>How far did the robot go with “%1”, along its forward axis (m)?</source>
        <translation>Jak daleko robot s „%1“ došel podél své přední osy (m)?</translation>
    </message>
    <message>
        <source>Record robot&apos;s Δx…</source>
        <translation>Zapsat Δx robota…</translation>
    </message>
    <message>
        <source>After a run: enter how far the robot went; the Gaits dock shows it beside the simulated Δx</source>
        <translation>Po běhu zadejte, jak daleko robot došel; panel Chůze to ukáže vedle simulovaného Δx</translation>
    </message>
</context>
<context>
    <name>loco::RunControls</name>
    <message>
        <source>&amp;Start</source>
        <translation>&amp;Spustit</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>Po&amp;zastavit</translation>
    </message>
    <message>
        <source>Finish the current iteration, then hold; the run stays in memory (and in the checkpoint file, if one is set)</source>
        <translation>Dokončit aktuální iteraci a pak čekat; běh zůstane v paměti (a v souboru kontrolního bodu, je-li nastaven)</translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation>P&amp;okračovat</translation>
    </message>
    <message>
        <source>Continue the paused run</source>
        <translation>Pokračovat v pozastaveném běhu</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>Zastav&amp;it</translation>
    </message>
    <message>
        <source>End the run after the current iteration and add its best gait to the project; Continue goes on from there</source>
        <translation>Ukončit běh po aktuální iteraci a přidat jeho nejlepší chůzi do projektu; tlačítkem Navázat pak pokračujete odtud</translation>
    </message>
    <message>
        <source>Co&amp;ntinue</source>
        <translation>Na&amp;vázat</translation>
    </message>
    <message>
        <source>Continue from checkpoint…</source>
        <translation>Pokračovat z kontrolního bodu…</translation>
    </message>
</context>
<context>
    <name>loco::SetFailuresCommand</name>
    <message>
        <source>Use the robot&apos;s diagnosis: every module healthy</source>
        <translation>Použít diagnózu robota: všechny moduly zdravé</translation>
    </message>
    <message>
        <source>Use the robot&apos;s diagnosis: %1</source>
        <translation>Použít diagnózu robota: %1</translation>
    </message>
</context>
<context>
    <name>loco::SettingsBinding</name>
    <message>
        <source>Change “%1”</source>
        <translation>Změnit „%1“</translation>
    </message>
</context>
<context>
    <name>loco::ShapeGallery</name>
    <message>
        <source>Suggested shapes</source>
        <translation>Navržené tvary</translation>
    </message>
    <message>
        <source>%1. %2</source>
        <translation>%1. %2</translation>
    </message>
    <message>
        <source>Δx %1 m</source>
        <translation>Δx %1 m</translation>
    </message>
    <message>
        <source>worst %1 m</source>
        <translation>nejhorší %1 m</translation>
    </message>
    <message>
        <source>%1: score %2, from %3</source>
        <translation>%1: skóre %2, původ %3</translation>
    </message>
    <message numerus="yes">
        <source>%n module(s); budget %1, %2 true evaluations</source>
        <translation>
            <numerusform>%n modul; rozpočet %1, %2 skutečných vyhodnocení</numerusform>
            <numerusform>%n moduly; rozpočet %1, %2 skutečných vyhodnocení</numerusform>
            <numerusform>%n modulů; rozpočet %1, %2 skutečných vyhodnocení</numerusform>
        </translation>
    </message>
    <message>
        <source>Worst single failure: %1</source>
        <translation>Nejhorší jednotlivá porucha: %1</translation>
    </message>
    <message>
        <source>Dropped: it did not move at its first budget.</source>
        <translation>Vyřazen: při prvním rozpočtu se nepohnul.</translation>
    </message>
    <message>
        <source>Double-click to open it with its gait in a new window.</source>
        <translation>Dvojklikem jej otevřete i s chůzí v novém okně.</translation>
    </message>
</context>
<context>
    <name>loco::ShapeLibrary</name>
    <message>
        <source>Shape library</source>
        <translation>Knihovna tvarů</translation>
    </message>
    <message>
        <source>(has problems)</source>
        <translation>(obsahuje problémy)</translation>
    </message>
</context>
<context>
    <name>loco::SignalsJob</name>
    <message>
        <source>The gait does not fit this robot.</source>
        <translation>Chůze neodpovídá tomuto robotovi.</translation>
    </message>
</context>
<context>
    <name>loco::SignalsPlot</name>
    <message>
        <source>module %1</source>
        <translation>modul %1</translation>
    </message>
    <message>
        <source>module %1 actual</source>
        <translation>modul %1 skutečnost</translation>
    </message>
    <message>
        <source>travelling wave</source>
        <translation>postupná vlna</translation>
    </message>
    <message>
        <source>%1, failures %2</source>
        <translation>%1, poruchy %2</translation>
    </message>
    <message>
        <source>Export signals</source>
        <translation>Exportovat signály</translation>
    </message>
    <message>
        <source>PNG image (*.png);;PDF document (*.pdf);;SVG image (*.svg)</source>
        <translation>Obrázek PNG (*.png);;Dokument PDF (*.pdf);;Obrázek SVG (*.svg)</translation>
    </message>
    <message>
        <source>Could not write %1.</source>
        <translation>Soubor %1 nelze zapsat.</translation>
    </message>
    <message>
        <source>target (solid)</source>
        <translation>cíl (plná)</translation>
    </message>
    <message>
        <source>actual (dashed)</source>
        <translation>skutečnost (čárkovaná)</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>čas (s)</translation>
    </message>
    <message>
        <source>hinge angle (rad)</source>
        <translation>úhel kloubu (rad)</translation>
    </message>
    <message>
        <source>frequency (Hz)</source>
        <translation>frekvence (Hz)</translation>
    </message>
    <message>
        <source>target amplitude (rad)</source>
        <translation>cílová amplituda (rad)</translation>
    </message>
    <message>
        <source>hinge limit %1 Hz
(%2 rad/s at A = %3 rad)</source>
        <translation>limit kloubu %1 Hz
(%2 rad/s při A = %3 rad)</translation>
    </message>
    <message>
        <source>Simulating…</source>
        <translation>Simulace…</translation>
    </message>
    <message>
        <source>No signals yet.</source>
        <translation>Zatím žádné signály.</translation>
    </message>
    <message>
        <source>Modules: %1</source>
        <translation>Moduly: %1</translation>
    </message>
    <message>
        <source>%1 — stopped early: %2</source>
        <translation>%1 — předčasně zastaveno: %2</translation>
    </message>
    <message>
        <source>&amp;Seconds:</source>
        <translation>&amp;Sekundy:</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Zrušit</translation>
    </message>
    <message>
        <source>Simulate</source>
        <translation>Simulovat</translation>
    </message>
    <message>
        <source>Simulate the current gait (or the travelling wave) under the current failures.</source>
        <translation>Simulovat aktuální chůzi (nebo postupnou vlnu) s aktuálními poruchami.</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Exportovat…</translation>
    </message>
    <message>
        <source>module %1 (%2)</source>
        <translation>modul %1 (%2)</translation>
    </message>
</context>
<context>
    <name>loco::SimView</name>
    <message>
        <source>Best gait so far</source>
        <translation>Dosud nejlepší chůze</translation>
    </message>
    <message>
        <source>There is no robot to simulate.</source>
        <translation>Není žádný robot k simulaci.</translation>
    </message>
    <message>
        <source>The robot is not valid: %1</source>
        <translation>Robot není platný: %1</translation>
    </message>
    <message>
        <source>Live 3D view</source>
        <translation>Živý 3D pohled</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pozastavit</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>Přehrát</translation>
    </message>
    <message>
        <source>Pause the simulation (Space)</source>
        <translation>Pozastavit simulaci (Space)</translation>
    </message>
    <message>
        <source>Play the simulation (Space)</source>
        <translation>Spustit simulaci (Space)</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Krok</translation>
    </message>
    <message>
        <source>Advance one frame while paused (S or Right)</source>
        <translation>Při pozastavení posunout o jeden snímek (S nebo Right)</translation>
    </message>
    <message>
        <source>Restart</source>
        <translation>Restartovat</translation>
    </message>
    <message>
        <source>Start the gait again from the start pose (Home)</source>
        <translation>Spustit chůzi znovu z výchozí polohy (Home)</translation>
    </message>
    <message>
        <source>Follow</source>
        <translation>Sledovat</translation>
    </message>
    <message>
        <source>Keep the camera on the robot (F)</source>
        <translation>Držet kameru na robotovi (F)</translation>
    </message>
    <message>
        <source>Reset camera</source>
        <translation>Obnovit kameru</translation>
    </message>
    <message>
        <source>Look at the whole robot from the default angle (R)</source>
        <translation>Zobrazit celého robota z výchozího úhlu (R)</translation>
    </message>
    <message>
        <source>Starting the simulation…</source>
        <translation>Spouštění simulace…</translation>
    </message>
    <message>
        <source>Forward</source>
        <translation>Vpřed</translation>
    </message>
    <message>
        <source>Backward</source>
        <translation>Vzad</translation>
    </message>
    <message>
        <source>Rotate left</source>
        <translation>Otáčení vlevo</translation>
    </message>
    <message>
        <source>Rotate right</source>
        <translation>Otáčení vpravo</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Pozastaveno</translation>
    </message>
    <message>
        <source>As fast as possible</source>
        <translation>Co nejrychleji</translation>
    </message>
    <message>
        <source>%1× speed</source>
        <translation>rychlost %1×</translation>
    </message>
    <message>
        <source>t = %1 s · %2</source>
        <translation>t = %1 s · %2</translation>
    </message>
    <message>
        <source>%1× real time · %2 fps</source>
        <translation>%1× reálného času · %2 fps</translation>
    </message>
    <message>
        <source>Module %1</source>
        <translation>Modul %1</translation>
    </message>
    <message>
        <source>Healthy</source>
        <translation>Zdravý</translation>
    </message>
    <message>
        <source>Stuck at 0 rad</source>
        <translation>Zaseknutý na 0 rad</translation>
    </message>
    <message>
        <source>Limp (no torque)</source>
        <translation>Bez síly (žádný moment)</translation>
    </message>
    <message>
        <source>Weak (half torque)</source>
        <translation>Slabý (poloviční moment)</translation>
    </message>
    <message>
        <source>Measure</source>
        <translation>Měření</translation>
    </message>
    <message>
        <source>Δx %1 m = %2 module lengths · Δy %3 m</source>
        <translation>Δx %1 m = %2 délek modulu · Δy %3 m</translation>
    </message>
    <message>
        <source>heading change %1 rad (%2°)</source>
        <translation>změna směru %1 rad (%2°)</translation>
    </message>
    <message>
        <source>Eq. 4.1 so far: %1 (a = 1, b = 2, module lengths)</source>
        <translation>Rov. 4.1 zatím: %1 (a = 1, b = 2, délky modulu)</translation>
    </message>
    <message>
        <source>grid: fine lines 1 module length (%1 m), bold lines 1 m</source>
        <translation>mřížka: tenké čáry 1 délka modulu (%1 m), silné čáry 1 m</translation>
    </message>
    <message>
        <source>Show the centre&apos;s trail, the chosen modules&apos; trails (right-click a module) and the distance, heading and Eq. 4.1 read-outs (M)</source>
        <translation>Ukázat stopu středu, stopy zvolených modulů (pravé tlačítko na modulu) a údaje o vzdálenosti, směru a rov. 4.1 (M)</translation>
    </message>
    <message>
        <source>Draw its trail</source>
        <translation>Kreslit jeho stopu</translation>
    </message>
    <message>
        <source>Draw module %1&apos;s path on the ground in its colour, beside the centre&apos;s</source>
        <translation>Kreslit dráhu modulu %1 po zemi v jeho barvě vedle dráhy středu</translation>
    </message>
    <message>
        <source>Module &amp;Numbers</source>
        <translation>Čísla &amp;modulů</translation>
    </message>
    <message>
        <source>Show each module&apos;s number on its cube, as the editor numbers them (N in the 3D view)</source>
        <translation>Ukázat na každé krychli číslo modulu, jak je čísluje editor (N ve 3D pohledu)</translation>
    </message>
</context>
<context>
    <name>loco::SimulationWorker</name>
    <message>
        <source>The gait does not fit the robot.</source>
        <translation>Chůze neodpovídá robotovi.</translation>
    </message>
    <message>
        <source>The simulation became unstable: %1</source>
        <translation>Simulace se stala nestabilní: %1</translation>
    </message>
    <message>
        <source>The simulation failed: %1</source>
        <translation>Simulace selhala: %1</translation>
    </message>
    <message>
        <source>Cannot draw the robot: %1</source>
        <translation>Robota nelze vykreslit: %1</translation>
    </message>
</context>
<context>
    <name>loco::SuggestShapesDialog</name>
    <message>
        <source>Allow at least one module orientation.</source>
        <translation>Povolte alespoň jednu orientaci modulu.</translation>
    </message>
    <message>
        <source>Start from my shape: the robot is not valid yet.</source>
        <translation>Začít od mého tvaru: robot zatím není platný.</translation>
    </message>
    <message>
        <source>Start from my shape: module %1 has an orientation the search does not allow (%2).</source>
        <translation>Začít od mého tvaru: modul %1 má orientaci, kterou hledání nepovoluje (%2).</translation>
    </message>
    <message>
        <source>The search could not run: %1</source>
        <translation>Hledání nelze spustit: %1</translation>
    </message>
    <message>
        <source>Continuing the search…</source>
        <translation>Pokračuje se v hledání…</translation>
    </message>
    <message>
        <source>Searching…</source>
        <translation>Hledá se…</translation>
    </message>
    <message numerus="yes">
        <source>%n shape(s) scored, %1 true evaluations; best so far %2, Δx %3 m</source>
        <translation>
            <numerusform>Ohodnocen %n tvar, %1 skutečných vyhodnocení; zatím nejlepší %2, Δx %3 m</numerusform>
            <numerusform>Ohodnoceny %n tvary, %1 skutečných vyhodnocení; zatím nejlepší %2, Δx %3 m</numerusform>
            <numerusform>Ohodnoceno %n tvarů, %1 skutečných vyhodnocení; zatím nejlepší %2, Δx %3 m</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Suggest shapes (%n shape(s))</source>
        <translation>
            <numerusform>Navrhnout tvary (%n tvar)</numerusform>
            <numerusform>Navrhnout tvary (%n tvary)</numerusform>
            <numerusform>Navrhnout tvary (%n tvarů)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Done: %n shape(s) scored, stored in the project. Double-click one to open it.</source>
        <translation>
            <numerusform>Hotovo: ohodnocen %n tvar, uložen v projektu. Dvojklikem jej otevřete.</numerusform>
            <numerusform>Hotovo: ohodnoceny %n tvary, uloženy v projektu. Dvojklikem některý otevřete.</numerusform>
            <numerusform>Hotovo: ohodnoceno %n tvarů, uloženy v projektu. Dvojklikem některý otevřete.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Keep a cancelled shape search (%n shape(s))</source>
        <translation>
            <numerusform>Ponechat zrušené hledání tvarů (%n tvar)</numerusform>
            <numerusform>Ponechat zrušené hledání tvarů (%n tvary)</numerusform>
            <numerusform>Ponechat zrušené hledání tvarů (%n tvarů)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Cancelled. %n scored shape(s) kept in the project; Continue goes on from them.</source>
        <translation>
            <numerusform>Zrušeno. %n ohodnocený tvar zůstává v projektu; Pokračovat naváže na něj.</numerusform>
            <numerusform>Zrušeno. %n ohodnocené tvary zůstávají v projektu; Pokračovat na ně naváže.</numerusform>
            <numerusform>Zrušeno. %n ohodnocených tvarů zůstává v projektu; Pokračovat na ně naváže.</numerusform>
        </translation>
    </message>
    <message>
        <source>Cancelled before the first shape was scored.</source>
        <translation>Zrušeno dříve, než byl ohodnocen první tvar.</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Zrušit</translation>
    </message>
    <message>
        <source>Continue</source>
        <translation>Pokračovat</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Spustit</translation>
    </message>
    <message>
        <source>Suggest shapes</source>
        <translation>Navrhnout tvary</translation>
    </message>
    <message>
        <source>&amp;Modules:</source>
        <translation>&amp;Moduly:</translation>
    </message>
    <message>
        <source>How many modules every suggested shape has.</source>
        <translation>Kolik modulů má každý navržený tvar.</translation>
    </message>
    <message>
        <source>Orientations:</source>
        <translation>Orientace:</translation>
    </message>
    <message>
        <source>Allow %1</source>
        <translation>Povolit %1</translation>
    </message>
    <message>
        <source>Pitch only</source>
        <translation>Jen klopení</translation>
    </message>
    <message>
        <source>All</source>
        <translation>Všechny</translation>
    </message>
    <message>
        <source>Start from &amp;my shape</source>
        <translation>Začít od &amp;mého tvaru</translation>
    </message>
    <message>
        <source>The current robot is the search&apos;s first parent; its variations follow.</source>
        <translation>Současný robot je prvním rodičem hledání; následují jeho obměny.</translation>
    </message>
    <message>
        <source>&amp;Failures in the score:</source>
        <translation>&amp;Poruchy ve skóre:</translation>
    </message>
    <message>
        <source>none (healthy robot only)</source>
        <translation>žádné (jen zdravý robot)</translation>
    </message>
    <message>
        <source>worst single stuck module</source>
        <translation>nejhorší jednotlivý zaseknutý modul</translation>
    </message>
    <message>
        <source>mean over single stuck modules</source>
        <translation>průměr přes jednotlivé zaseknuté moduly</translation>
    </message>
    <message>
        <source>&amp;Weight:</source>
        <translation>&amp;Váha:</translation>
    </message>
    <message>
        <source>The score is (1 − weight) × healthy + weight × the failures&apos; fitness.</source>
        <translation>Skóre je (1 − váha) × zdravý + váha × fitness při poruchách.</translation>
    </message>
    <message>
        <source>&amp;Time budget:</source>
        <translation>Časový &amp;rozpočet:</translation>
    </message>
    <message>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <source>Wall-clock minutes; the search stops at the end of the shape under way.</source>
        <translation>Minuty skutečného času; hledání skončí po dokončení právě hodnoceného tvaru.</translation>
    </message>
    <message>
        <source>S&amp;eed:</source>
        <translation>S&amp;emínko:</translation>
    </message>
    <message numerus="yes">
        <source>Start from my shape: the robot has %n module(s), the search&apos;s shapes %1.</source>
        <translation>
            <numerusform>Začít od mého tvaru: robot má %n modul, tvary hledání %1.</numerusform>
            <numerusform>Začít od mého tvaru: robot má %n moduly, tvary hledání %1.</numerusform>
            <numerusform>Začít od mého tvaru: robot má %n modulů, tvary hledání %1.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>loco::TelemetryPlot</name>
    <message>
        <source>Gait time (s)</source>
        <translation>Čas chůze (s)</translation>
    </message>
    <message>
        <source>Hinge angle (rad)</source>
        <translation>Úhel kloubu (rad)</translation>
    </message>
    <message>
        <source>robot: commanded</source>
        <translation>robot: požadovaný</translation>
    </message>
    <message>
        <source>robot: actual</source>
        <translation>robot: skutečný</translation>
    </message>
    <message>
        <source>simulation: actual</source>
        <translation>simulace: skutečný</translation>
    </message>
    <message>
        <source>Module %1</source>
        <translation>Modul %1</translation>
    </message>
    <message>
        <source>Show every module or only one</source>
        <translation>Zobrazit všechny moduly, nebo jen jeden</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Exportovat…</translation>
    </message>
    <message>
        <source>Save the plot as PNG, SVG or PDF</source>
        <translation>Uložit graf jako PNG, SVG nebo PDF</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Vymazat</translation>
    </message>
    <message>
        <source>Forget the robot&apos;s samples (the simulation stays)</source>
        <translation>Zahodit vzorky z robota (simulace zůstane)</translation>
    </message>
    <message>
        <source>Telemetry</source>
        <translation>Telemetrie</translation>
    </message>
    <message>
        <source>Telemetry against the simulation of %1</source>
        <translation>Telemetrie v porovnání se simulací %1</translation>
    </message>
    <message>
        <source>All modules</source>
        <translation>Všechny moduly</translation>
    </message>
    <message>
        <source>Export telemetry plot</source>
        <translation>Exportovat graf telemetrie</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG image (*.svg);;PDF document (*.pdf)</source>
        <translation>Obrázek PNG (*.png);;Obrázek SVG (*.svg);;Dokument PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Could not write %1.</source>
        <translation>Soubor %1 nelze zapsat.</translation>
    </message>
</context>
<context>
    <name>loco::TrialBox</name>
    <message>
        <source>Pose from: %1</source>
        <translation>Poloha z: %1</translation>
    </message>
    <message>
        <source>Trial of “%1” for %2 s, poses from %3…</source>
        <translation>Pokus s „%1“ na %2 s, polohy z %3…</translation>
    </message>
    <message>
        <source>Put the robot back</source>
        <translation>Vraťte robota zpět</translation>
    </message>
    <message>
        <source>Put the robot on its start mark, facing forward, then press OK to run “%1”.</source>
        <translation>Postavte robota na startovní značku čelem vpřed a stiskněte OK, aby se spustila „%1“.</translation>
    </message>
    <message>
        <source>Trial failed: %1</source>
        <translation>Pokus selhal: %1</translation>
    </message>
    <message>
        <source>Trial done: %1</source>
        <translation>Pokus hotov: %1</translation>
    </message>
    <message>
        <source>Cancel trial</source>
        <translation>Zrušit pokus</translation>
    </message>
    <message>
        <source>T&amp;rial</source>
        <translation>&amp;Pokus</translation>
    </message>
    <message>
        <source>Connect to a robot first.</source>
        <translation>Nejprve se připojte k robotovi.</translation>
    </message>
    <message>
        <source>Push a gait first: a trial runs the gait the robot holds.</source>
        <translation>Nejprve odešlete chůzi: pokus spouští chůzi, kterou robot má.</translation>
    </message>
    <message>
        <source>Name a pose source: a robot on a serial line has no tracker beside its link.</source>
        <translation>Zadejte zdroj polohy: robot na sériové lince nemá sledování vedle svého spojení.</translation>
    </message>
    <message>
        <source>Stop the robot and drop this trial</source>
        <translation>Zastavit robota a zahodit tento pokus</translation>
    </message>
    <message>
        <source>Put the robot back, run “%1” for the seconds below, measure it by its tracker and record the Δx</source>
        <translation>Vrátit robota zpět, spustit „%1“ na zadané sekundy, změřit ho sledováním a zapsat Δx</translation>
    </message>
    <message>
        <source>Trial</source>
        <translation>Pokus</translation>
    </message>
    <message>
        <source>Pose &amp;from:</source>
        <translation>Poloha &amp;z:</translation>
    </message>
    <message>
        <source>beside the link (its port + 1)</source>
        <translation>vedle spojení (jeho port + 1)</translation>
    </message>
    <message>
        <source>The tracker: tcp://HOST:PORT or udp://HOST:PORT, one &apos;t x y heading&apos; line per pose (docs/pose-source.md)</source>
        <translation>Sledování: tcp://HOST:PORT nebo udp://HOST:PORT, jeden řádek „t x y směr“ na polohu (docs/pose-source.md)</translation>
    </message>
    <message>
        <source>Seconds:</source>
        <translation>Sekundy:</translation>
    </message>
    <message>
        <source>robot %1 m, simulator %2 m</source>
        <translation>robot %1 m, simulátor %2 m</translation>
    </message>
    <message>
        <source>%1: %2 %</source>
        <translation>%1: %2 %</translation>
    </message>
    <message>
        <source>No trial yet.</source>
        <translation>Zatím žádný pokus.</translation>
    </message>
</context>
<context>
    <name>loco::UserGuide</name>
    <message>
        <source>LocoStudio User Guide</source>
        <translation>Uživatelská příručka LocoStudia</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>LocoStudio: modular-robot locomotion studio</source>
        <translation>LocoStudio: studio pro lokomoci modulárních robotů</translation>
    </message>
    <message>
        <source>Robot file (.grid) to open.</source>
        <translation>Soubor robota (.grid), který se má otevřít.</translation>
    </message>
    <message>
        <source>Measure start-up, frame rate, GUI latency and memory during a PSO run of S seconds on two threads with FILE (default: snake5); print JSON and quit.</source>
        <translation>Změřit spuštění, snímkovou frekvenci, odezvu GUI a paměť během běhu PSO trvajícího S sekund ve dvou vláknech se souborem FILE (výchozí: snake5); vypsat JSON a skončit.</translation>
    </message>
</context>
</TS>
