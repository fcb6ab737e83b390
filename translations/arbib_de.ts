<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>arbib::ArenaView</name>
    <message>
        <source>Wheel: zoom. Drag: pan. Double-click: fit to window.</source>
        <translation>Mausrad: Zoom. Ziehen: verschieben. Doppelklick: an Fenster anpassen.</translation>
    </message>
</context>
<context>
    <name>arbib::BuiltinWorlds</name>
    <message>
        <source>no built-in world of this name (known: %1)</source>
        <translation>keine eingebaute Welt dieses Namens (bekannt: %1)</translation>
    </message>
    <message>
        <source>not a built-in world (%1) and not a .json or .world file</source>
        <translation>weder eine eingebaute Welt (%1) noch eine .json- oder .world-Datei</translation>
    </message>
</context>
<context>
    <name>arbib::CalibrationFit</name>
    <message>
        <source>no open-space readings: the offsets and the light baseline need them</source>
        <translation>keine Messungen im freien Raum: Offsets und Licht-Grundwert brauchen sie</translation>
    </message>
    <message>
        <source>IR sensor %1: only %2 placement(s) without saturation (1023); at least three distances are needed, farther from the wall</source>
        <translation>IR-Sensor %1: nur %2 Aufstellung(en) ohne Sättigung (1023); mindestens drei Abstände sind nötig, weiter von der Wand</translation>
    </message>
    <message>
        <source>IR sensor %1: its reading does not grow as the wall comes nearer (fitted gain %2): is the sensor covered, broken, or were the placements wrong?</source>
        <translation>IR-Sensor %1: sein Wert steigt nicht, wenn die Wand näher kommt (angepasster Verstärkungsfaktor %2): ist der Sensor verdeckt, defekt, oder waren die Aufstellungen falsch?</translation>
    </message>
    <message>
        <source>light sensor %1 reads %2 in open space, far brighter than a room without a lamp near (a Khepera reads ~400-500 there): is a lamp on the robot?</source>
        <translation>Lichtsensor %1 misst im freien Raum %2, weit heller als ein Raum ohne nahe Lampe (ein Khepera misst dort ~400-500): leuchtet eine Lampe auf den Roboter?</translation>
    </message>
</context>
<context>
    <name>arbib::CalibrationRig</name>
    <message>
        <source>the robot in open space: nothing within 20 cm of it, and no lamp near (this reads the ambient baseline)</source>
        <translation>der Roboter im freien Raum: nichts im Umkreis von 20 cm und keine Lampe in der Nähe (so wird der Umgebungs-Grundwert gemessen)</translation>
    </message>
    <message>
        <source>sensor %1 facing the wall squarely, %2 mm from it (the body&apos;s edge about %3 mm)</source>
        <translation>Sensor %1 gerade zur Wand, %2 mm entfernt (der Gehäuserand etwa %3 mm)</translation>
    </message>
    <message>
        <source> and </source>
        <translation> und </translation>
    </message>
</context>
<context>
    <name>arbib::CalibrationWizard</name>
    <message>
        <source>IR %1 %2 ± %3</source>
        <translation>IR %1 %2 ± %3</translation>
    </message>
    <message>
        <source>light 0 %1</source>
        <translation>Licht 0 %1</translation>
    </message>
    <message>
        <source>Last placement read: %1 (mean ± sd of %2 reads).</source>
        <translation>Letzte Aufstellung gemessen: %1 (Mittel ± Standardabweichung aus %2 Messungen).</translation>
    </message>
    <message>
        <source>Place the robot and read its sensors</source>
        <translation>Roboter aufstellen und Sensoren messen</translation>
    </message>
    <message>
        <source>A flat, light wall; place the robot as each step shows, then press Read sensors.</source>
        <translation>Eine ebene, helle Wand; stellen Sie den Roboter wie im jeweiligen Schritt gezeigt auf und drücken Sie dann Sensoren messen.</translation>
    </message>
    <message>
        <source>The fitted calibration</source>
        <translation>Die angepasste Kalibrierung</translation>
    </message>
    <message>
        <source>Each IR sensor&apos;s readings (points: means over the reads; hollow: saturated, left out) against its fitted curve gain × Khepera II curve + offset. Finish saves the calibration and the connection uses it.</source>
        <translation>Die Messwerte jedes IR-Sensors (Punkte: Mittel der Messungen; hohl: gesättigt, ausgelassen) gegen seine angepasste Kurve Verstärkung × Khepera-II-Kurve + Offset. Fertigstellen speichert die Kalibrierung, die Verbindung verwendet sie.</translation>
    </message>
    <message>
        <source>Calibrate the Khepera&apos;s Sensors</source>
        <translation>Sensoren des Khepera kalibrieren</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <source>&lt;p&gt;Every Khepera&apos;s IR sensors read differently, from one another and from the model the networks were evolved on. This wizard fits each sensor&apos;s gain and offset to the simulator&apos;s Khepera II curve from readings at known distances from a wall, and the ambient light baseline of each light sensor in open space (docs/calibration.md).&lt;/p&gt;&lt;p&gt;It takes %1 placements: six directions (so that every sensor faces the wall) at each of the distances 15, 20, 30, 40, 60 and 80 mm, then open space. The robot does not drive.&lt;/p&gt;&lt;p&gt;Robot: %2&lt;/p&gt;</source>
        <translation>&lt;p&gt;Die IR-Sensoren jedes Khepera messen unterschiedlich, untereinander und gegenüber dem Modell, auf dem die Netze evolviert wurden. Dieser Assistent passt Verstärkung und Offset jedes Sensors an die Khepera-II-Kurve des Simulators an, aus Messungen in bekannten Abständen zu einer Wand, und den Umgebungslicht-Grundwert jedes Lichtsensors im freien Raum (docs/calibration.md).&lt;/p&gt;&lt;p&gt;Er braucht %1 Aufstellungen: sechs Richtungen (damit jeder Sensor zur Wand zeigt) in jedem der Abstände 15, 20, 30, 40, 60 und 80 mm, dann den freien Raum. Der Roboter fährt nicht.&lt;/p&gt;&lt;p&gt;Roboter: %2&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Reads of every sensor at each placement; their mean is fitted</source>
        <translation>Messungen jedes Sensors je Aufstellung; ihr Mittel wird angepasst</translation>
    </message>
    <message>
        <source>&amp;Reads per placement:</source>
        <translation>&amp;Messungen je Aufstellung:</translation>
    </message>
    <message>
        <source>Distances are from the sensor; the body&apos;s edge is about 2.5 mm nearer the wall, so a ruler or a spacer block against the edge works. The robot does not drive.</source>
        <translation>Abstände gelten ab dem Sensor; der Gehäuserand ist etwa 2,5 mm näher an der Wand, ein Lineal oder ein Abstandsklotz am Rand genügt. Der Roboter fährt nicht.</translation>
    </message>
    <message>
        <source>&amp;Read sensors</source>
        <translation>Sensoren &amp;messen</translation>
    </message>
    <message>
        <source>Back one &amp;step</source>
        <translation>Einen &amp;Schritt zurück</translation>
    </message>
    <message>
        <source>Show:</source>
        <translation>Anzeigen:</translation>
    </message>
    <message>
        <source>all IR sensors</source>
        <translation>alle IR-Sensoren</translation>
    </message>
    <message>
        <source>IR sensor %1</source>
        <translation>IR-Sensor %1</translation>
    </message>
    <message>
        <source>sensor to wall (mm); open space drawn at %1</source>
        <translation>Sensor bis Wand (mm); freier Raum bei %1 gezeichnet</translation>
    </message>
    <message>
        <source>IR reading (raw)</source>
        <translation>IR-Messwert (roh)</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>Verstärkung</translation>
    </message>
    <message>
        <source>Offset</source>
        <translation>Offset</translation>
    </message>
    <message>
        <source>RMS residual</source>
        <translation>RMS-Residuum</translation>
    </message>
    <message>
        <source>Max residual</source>
        <translation>Max. Residuum</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <source>Light baseline</source>
        <translation>Licht-Grundwert</translation>
    </message>
    <message>
        <source>IR %1</source>
        <translation>IR %1</translation>
    </message>
    <message>
        <source>Save as:</source>
        <translation>Speichern unter:</translation>
    </message>
    <message>
        <source>calibration file (.json)</source>
        <translation>Kalibrierdatei (.json)</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Save Calibration</source>
        <translation>Kalibrierung speichern</translation>
    </message>
    <message>
        <source>Calibration (*.json)</source>
        <translation>Kalibrierung (*.json)</translation>
    </message>
    <message>
        <source>The robot answered: %1</source>
        <translation>Der Roboter antwortete: %1</translation>
    </message>
    <message>
        <source>&amp;Reconnect</source>
        <translation>&amp;Neu verbinden</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Verbinde mit %1…</translation>
    </message>
    <message>
        <source>All %1 placements read.</source>
        <translation>Alle %1 Aufstellungen gemessen.</translation>
    </message>
    <message>
        <source>Press Next for the fit.</source>
        <translation>Weiter drücken für die Anpassung.</translation>
    </message>
    <message>
        <source>Step %1 of %2</source>
        <translation>Schritt %1 von %2</translation>
    </message>
    <message>
        <source>Place %1.</source>
        <translation>Aufstellen: %1.</translation>
    </message>
    <message>
        <source>nothing measured yet</source>
        <translation>noch nichts gemessen</translation>
    </message>
    <message>
        <source>IR %1 fit</source>
        <translation>IR %1 Anpassung</translation>
    </message>
    <message>
        <source>IR %1 readings</source>
        <translation>IR %1 Messwerte</translation>
    </message>
</context>
<context>
    <name>arbib::ConnectionDialog</name>
    <message>
        <source>Pick a listed serial port or type a device path</source>
        <translation>Eine aufgeführte serielle Schnittstelle wählen oder einen Gerätepfad eingeben</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Aktualisieren</translation>
    </message>
    <message>
        <source>List the serial ports again</source>
        <translation>Die seriellen Schnittstellen neu auflisten</translation>
    </message>
    <message>
        <source>&amp;Port:</source>
        <translation>&amp;Schnittstelle:</translation>
    </message>
    <message>
        <source>%1 (default)</source>
        <translation>%1 (Standard)</translation>
    </message>
    <message>
        <source>&amp;Baud rate:</source>
        <translation>&amp;Baudrate:</translation>
    </message>
    <message>
        <source>&amp;Test</source>
        <translation>&amp;Testen</translation>
    </message>
    <message>
        <source>The robot answered: %1</source>
        <translation>Der Roboter antwortete: %1</translation>
    </message>
    <message>
        <source>Asking %1 for its version…</source>
        <translation>Frage %1 nach seiner Version…</translation>
    </message>
    <message>
        <source>Khepera II (fitted to the calibration table)</source>
        <translation>Khepera II (an die Kalibriertabelle angepasst)</translation>
    </message>
    <message>
        <source>None (raw values)</source>
        <translation>Keine (Rohwerte)</translation>
    </message>
    <message>
        <source>How the robot&apos;s raw sensor values map to the values the network was evolved with (docs/serial.md)</source>
        <translation>Wie die rohen Sensorwerte des Roboters auf die Werte abgebildet werden, mit denen das Netz evolviert wurde (docs/serial.md)</translation>
    </message>
    <message>
        <source>File…</source>
        <translation>Datei…</translation>
    </message>
    <message>
        <source>Use an arbib-calibration JSON file</source>
        <translation>Eine arbib-calibration-JSON-Datei verwenden</translation>
    </message>
    <message>
        <source>&amp;Calibration:</source>
        <translation>&amp;Kalibrierung:</translation>
    </message>
    <message>
        <source> units (8 mm/s each)</source>
        <translation> Einheiten (je 8 mm/s)</translation>
    </message>
    <message>
        <source>The D speed sent at a full motor command</source>
        <translation>Die D-Geschwindigkeit bei vollem Motorbefehl</translation>
    </message>
    <message>
        <source>&amp;Maximum speed:</source>
        <translation>&amp;Höchstgeschwindigkeit:</translation>
    </message>
    <message>
        <source>Calibration File</source>
        <translation>Kalibrierdatei</translation>
    </message>
    <message>
        <source>Calibration (*.json);;All files (*)</source>
        <translation>Kalibrierung (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Ca&amp;librate…</source>
        <translation>Ka&amp;librieren…</translation>
    </message>
    <message>
        <source>Measure this robot&apos;s sensors at known distances from a wall and fit a calibration file (docs/calibration.md)</source>
        <translation>Die Sensoren dieses Roboters in bekannten Abständen zu einer Wand messen und eine Kalibrierdatei anpassen (docs/calibration.md)</translation>
    </message>
    <message>
        <source>Test abandoned for the calibration.</source>
        <translation>Test für die Kalibrierung abgebrochen.</translation>
    </message>
    <message>
        <source>Calibration saved to %1 and selected.</source>
        <translation>Kalibrierung in %1 gespeichert und ausgewählt.</translation>
    </message>
    <message>
        <source>Real Robot Connection</source>
        <translation>Verbindung zum echten Roboter</translation>
    </message>
    <message>
        <source>The serial port of the Khepera (mode 3 of the robot&apos;s mode switch) or of the e-puck (selector on 3; an e-puck 1 over Bluetooth is a port such as /dev/rfcomm0), or any device path, such as a pseudo-terminal made by &lt;tt&gt;arbib emulate --link /tmp/khepera&lt;/tt&gt;.</source>
        <translation>Die serielle Schnittstelle des Khepera (Modus 3 des Moduswahlschalters) oder des e-puck (Wahlschalter auf 3; ein e-puck 1 über Bluetooth ist eine Schnittstelle wie /dev/rfcomm0) oder ein beliebiger Gerätepfad, etwa ein Pseudoterminal von &lt;tt&gt;arbib emulate --link /tmp/khepera&lt;/tt&gt;.</translation>
    </message>
    <message>
        <source>Khepera</source>
        <translation>Khepera</translation>
    </message>
    <message>
        <source>e-puck</source>
        <translation>e-puck</translation>
    </message>
    <message>
        <source>The robot on the line: its protocol, speed units and sensors</source>
        <translation>Der Roboter an der Leitung: sein Protokoll, seine Geschwindigkeitseinheiten und Sensoren</translation>
    </message>
    <message>
        <source>&amp;Robot:</source>
        <translation>&amp;Roboter:</translation>
    </message>
    <message>
        <source>Open the port, ask the robot for its version (Khepera B, e-puck V) and close</source>
        <translation>Schnittstelle öffnen, den Roboter nach seiner Version fragen (Khepera B, e-puck V) und schließen</translation>
    </message>
    <message>
        <source> steps/s (0.13 mm/s each)</source>
        <translation> Schritte/s (je 0,13 mm/s)</translation>
    </message>
    <message>
        <source>An e-puck&apos;s readings are mapped by the e-puck model (docs/robot-model.md); no calibration file is used</source>
        <translation>Die Messwerte eines e-puck werden vom e-puck-Modell umgerechnet (docs/robot-model.md); keine Kalibrierdatei wird verwendet</translation>
    </message>
</context>
<context>
    <name>arbib::ControlLoop</name>
    <message>
        <source>%1 is not connected</source>
        <translation>%1 ist nicht verbunden</translation>
    </message>
</context>
<context>
    <name>arbib::DiagramExport</name>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>Network diagram</source>
        <translation>Netzdiagramm</translation>
    </message>
    <message>
        <source>Written by ARBIB Workbench</source>
        <translation>Geschrieben von ARBIB Workbench</translation>
    </message>
</context>
<context>
    <name>arbib::DiagramScene</name>
    <message>
        <source>Automatic layout</source>
        <translation>Automatische Anordnung</translation>
    </message>
    <message>
        <source>Synapse %1 is facilitatory: a facilitatory synapse can only act on a neuron-to-neuron synapse.</source>
        <translation>Synapse %1 ist fazilitierend: eine fazilitierende Synapse kann nur auf eine Synapse zwischen zwei Neuronen wirken.</translation>
    </message>
    <message>
        <source>Cannot add the facilitatory synapse: %1</source>
        <translation>Die fazilitierende Synapse kann nicht hinzugefügt werden: %1</translation>
    </message>
</context>
<context>
    <name>arbib::DisplayNames</name>
    <message>
        <source>sensory</source>
        <comment>neuron kind</comment>
        <translation>sensorisch</translation>
    </message>
    <message>
        <source>inter</source>
        <comment>neuron kind</comment>
        <translation>Inter</translation>
    </message>
    <message>
        <source>reflex</source>
        <comment>neuron kind</comment>
        <translation>Reflex</translation>
    </message>
    <message>
        <source>motor</source>
        <comment>neuron kind</comment>
        <translation>Motor</translation>
    </message>
    <message>
        <source>IR</source>
        <comment>sensor type</comment>
        <translation>IR</translation>
    </message>
    <message>
        <source>light</source>
        <comment>sensor type</comment>
        <translation>Licht</translation>
    </message>
    <message>
        <source>bump</source>
        <comment>sensor type</comment>
        <translation>Kontakt</translation>
    </message>
    <message>
        <source>direct</source>
        <comment>sensor mode</comment>
        <translation>direkt</translation>
    </message>
    <message>
        <source>inverse</source>
        <comment>sensor mode</comment>
        <translation>invers</translation>
    </message>
    <message>
        <source>left forward</source>
        <comment>motor role</comment>
        <translation>links vorwärts</translation>
    </message>
    <message>
        <source>left reverse</source>
        <comment>motor role</comment>
        <translation>links rückwärts</translation>
    </message>
    <message>
        <source>right forward</source>
        <comment>motor role</comment>
        <translation>rechts vorwärts</translation>
    </message>
    <message>
        <source>right reverse</source>
        <comment>motor role</comment>
        <translation>rechts rückwärts</translation>
    </message>
    <message>
        <source>wall</source>
        <comment>world object</comment>
        <translation>Wand</translation>
    </message>
    <message>
        <source>brick</source>
        <comment>world object</comment>
        <translation>Ziegel</translation>
    </message>
    <message>
        <source>lamp</source>
        <comment>world object</comment>
        <translation>Lampe</translation>
    </message>
    <message>
        <source>cork</source>
        <comment>world object</comment>
        <translation>Korken</translation>
    </message>
    <message>
        <source>rectangle</source>
        <comment>world object</comment>
        <translation>Rechteck</translation>
    </message>
    <message>
        <source>KSim</source>
        <comment>contact model</comment>
        <translation>KSim</translation>
    </message>
    <message>
        <source>friction</source>
        <comment>contact model</comment>
        <translation>Reibung</translation>
    </message>
    <message>
        <source>slide</source>
        <comment>contact model</comment>
        <translation>Gleiten</translation>
    </message>
    <message>
        <source>off</source>
        <comment>learning mode</comment>
        <translation>aus</translation>
    </message>
    <message>
        <source>Baldwinian</source>
        <comment>learning mode</comment>
        <translation>Baldwinsch</translation>
    </message>
    <message>
        <source>Lamarckian</source>
        <comment>learning mode</comment>
        <translation>lamarckistisch</translation>
    </message>
    <message>
        <source>wall-following</source>
        <comment>behaviour</comment>
        <translation>Wandfolgen</translation>
    </message>
    <message>
        <source>circling</source>
        <comment>behaviour</comment>
        <translation>Kreisen</translation>
    </message>
    <message>
        <source>stationary</source>
        <comment>behaviour</comment>
        <translation>Stillstand</translation>
    </message>
    <message>
        <source>phototaxis</source>
        <comment>behaviour</comment>
        <translation>Phototaxis</translation>
    </message>
    <message>
        <source>other</source>
        <comment>behaviour</comment>
        <translation>anderes</translation>
    </message>
</context>
<context>
    <name>arbib::EvolutionCheckpoint</name>
    <message>
        <source>expected a string of hexadecimal digits</source>
        <translation>erwartet wird eine Zeichenkette aus Hexadezimalziffern</translation>
    </message>
    <message>
        <source>%1 (config)</source>
        <translation>%1 (config)</translation>
    </message>
    <message>
        <source>expected 4 words</source>
        <translation>erwartet werden 4 Wörter</translation>
    </message>
    <message>
        <source>%1 individuals, the configuration says %2</source>
        <translation>%1 Individuen, laut Konfiguration %2</translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <translation>%1 bei %2</translation>
    </message>
</context>
<context>
    <name>arbib::EvolutionConfig</name>
    <message>
        <source>unknown key</source>
        <translation>unbekannter Schlüssel</translation>
    </message>
    <message>
        <source>expected a whole number</source>
        <translation>erwartet wird eine ganze Zahl</translation>
    </message>
    <message>
        <source>expected a world name or file</source>
        <translation>erwartet wird ein Weltname oder eine Weltdatei</translation>
    </message>
    <message>
        <source>unknown constructive function</source>
        <translation>unbekannte konstruktive Funktion</translation>
    </message>
    <message>
        <source>expected &quot;world&quot;, &quot;random&quot; or &quot;away&quot;, found &quot;%1&quot;</source>
        <translation>erwartet wird &quot;world&quot;, &quot;random&quot; oder &quot;away&quot;, gefunden &quot;%1&quot;</translation>
    </message>
    <message>
        <source>expected 20 numbers k0..k19, found %1</source>
        <translation>erwartet werden 20 Zahlen k0..k19, gefunden %1</translation>
    </message>
    <message>
        <source>expected a finite number within +-%1</source>
        <translation>erwartet wird eine endliche Zahl innerhalb ±%1</translation>
    </message>
    <message>
        <source>expected &quot;ksim&quot;, &quot;friction&quot; or &quot;slide&quot;, found &quot;%1&quot;</source>
        <translation>erwartet wird &quot;ksim&quot;, &quot;friction&quot; oder &quot;slide&quot;, gefunden &quot;%1&quot;</translation>
    </message>
    <message>
        <source>expected &quot;noisy&quot; or &quot;ksim&quot;, found &quot;%1&quot;</source>
        <translation>erwartet wird &quot;noisy&quot; oder &quot;ksim&quot;, gefunden &quot;%1&quot;</translation>
    </message>
    <message>
        <source>expected &quot;off&quot;, &quot;baldwinian&quot; or &quot;lamarckian&quot;, found &quot;%1&quot;</source>
        <translation>erwartet wird &quot;off&quot;, &quot;baldwinian&quot; oder &quot;lamarckian&quot;, gefunden &quot;%1&quot;</translation>
    </message>
    <message>
        <source>expected &quot;michel&quot; or &quot;khepera2&quot;</source>
        <translation>erwartet wird &quot;michel&quot; oder &quot;khepera2&quot;</translation>
    </message>
    <message>
        <source>population must be at least 2</source>
        <translation>population muss mindestens 2 sein</translation>
    </message>
    <message>
        <source>generations must be at least 1</source>
        <translation>generations muss mindestens 1 sein</translation>
    </message>
    <message>
        <source>runs must be at least 1</source>
        <translation>runs muss mindestens 1 sein</translation>
    </message>
    <message>
        <source>elite_count (%1) must be below the population (%2)</source>
        <translation>elite_count (%1) muss kleiner als die Population (%2) sein</translation>
    </message>
    <message>
        <source>seed must be below 2^53</source>
        <translation>seed muss kleiner als 2^53 sein</translation>
    </message>
    <message>
        <source>initial_operators_min must not exceed initial_operators_max</source>
        <translation>initial_operators_min darf initial_operators_max nicht überschreiten</translation>
    </message>
    <message>
        <source>operators.weight_min_mv must not exceed operators.weight_max_mv</source>
        <translation>operators.weight_min_mv darf operators.weight_max_mv nicht überschreiten</translation>
    </message>
    <message>
        <source>operators.delay_min_steps must not exceed operators.delay_max_steps</source>
        <translation>operators.delay_min_steps darf operators.delay_max_steps nicht überschreiten</translation>
    </message>
    <message>
        <source>operators.weights: at least one weight must be positive</source>
        <translation>operators.weights: mindestens ein Gewicht muss positiv sein</translation>
    </message>
    <message>
        <source>expected &quot;shift&quot;, &quot;rank&quot; or &quot;sigma&quot;, found &quot;%1&quot;</source>
        <translation>&quot;shift&quot;, &quot;rank&quot; oder &quot;sigma&quot; erwartet, &quot;%1&quot; gefunden</translation>
    </message>
    <message>
        <source>used only with &quot;selection&quot;: &quot;rank&quot;</source>
        <translation>nur mit &quot;selection&quot;: &quot;rank&quot; verwendet</translation>
    </message>
    <message>
        <source>expected &quot;bump&quot;, &quot;saturated_ir&quot;, &quot;forfeit&quot; or &quot;saturated_no_drive&quot;, found &quot;%1&quot;</source>
        <translation>&quot;bump&quot;, &quot;saturated_ir&quot;, &quot;forfeit&quot; oder &quot;saturated_no_drive&quot; erwartet, &quot;%1&quot; gefunden</translation>
    </message>
    <message>
        <source>expected &quot;khepera&quot; or &quot;epuck&quot;, found &quot;%1&quot;</source>
        <translation>&quot;khepera&quot; oder &quot;epuck&quot; erwartet, &quot;%1&quot; gefunden</translation>
    </message>
</context>
<context>
    <name>arbib::EvolutionController</name>
    <message>
        <source>has no config.json, so it holds no evolution job</source>
        <translation>hat keine config.json und enthält daher keinen Evolutionslauf</translation>
    </message>
</context>
<context>
    <name>arbib::EvolutionJob</name>
    <message>
        <source>cannot remove the earlier run</source>
        <translation>der frühere Lauf kann nicht entfernt werden</translation>
    </message>
    <message>
        <source>evolution configuration</source>
        <translation>Evolutionskonfiguration</translation>
    </message>
    <message>
        <source>has no config.json, so it holds no evolution job to resume</source>
        <translation>enthält keine config.json und damit keinen fortsetzbaren Evolutionsauftrag</translation>
    </message>
    <message>
        <source>the job was started with another configuration (hash %1, now %2); resume it with the same options, or use --force to start again</source>
        <translation>der Auftrag wurde mit einer anderen Konfiguration gestartet (Hash %1, jetzt %2); setzen Sie ihn mit denselben Optionen fort oder beginnen Sie mit --force neu</translation>
    </message>
    <message>
        <source>already exists and is not empty; use --resume to continue the job in it or --force to replace it</source>
        <translation>existiert bereits und ist nicht leer; mit --resume wird der Auftrag darin fortgesetzt, mit --force ersetzt</translation>
    </message>
    <message>
        <source>cannot create the directory</source>
        <translation>das Verzeichnis kann nicht angelegt werden</translation>
    </message>
    <message>
        <source>belongs to another job or run (run %1, config hash %2)</source>
        <translation>gehört zu einem anderen Auftrag oder Lauf (Lauf %1, Konfigurations-Hash %2)</translation>
    </message>
    <message>
        <source>the shared job has another configuration (hash %1, now %2)</source>
        <translation>der gemeinsame Auftrag hat eine andere Konfiguration (Hash %1, hier %2)</translation>
    </message>
    <message>
        <source>already exists and is not empty; use --resume to continue the run or --force to replace it</source>
        <translation>existiert bereits und ist nicht leer; --resume setzt den Lauf fort, --force ersetzt ihn</translation>
    </message>
    <message>
        <source>--run</source>
        <translation>--run</translation>
    </message>
    <message>
        <source>runs %1-%2 are not in the job&apos;s 0-%3</source>
        <translation>Läufe %1-%2 liegen nicht in den 0-%3 des Auftrags</translation>
    </message>
</context>
<context>
    <name>arbib::EvolutionPanel</name>
    <message>
        <source>IR sensor %1 sum</source>
        <translation>Summe IR-Sensor %1</translation>
    </message>
    <message>
        <source>light sensor %1 sum</source>
        <translation>Summe Lichtsensor %1</translation>
    </message>
    <message>
        <source>left forward spikes</source>
        <translation>Spikes links vorwärts</translation>
    </message>
    <message>
        <source>left reverse spikes</source>
        <translation>Spikes links rückwärts</translation>
    </message>
    <message>
        <source>right forward spikes</source>
        <translation>Spikes rechts vorwärts</translation>
    </message>
    <message>
        <source>right reverse spikes</source>
        <translation>Spikes rechts rückwärts</translation>
    </message>
    <message>
        <source>Setup</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>Progress</source>
        <translation>Fortschritt</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Starten</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stoppen</translation>
    </message>
    <message>
        <source>Resume a Job…</source>
        <translation>Lauf fortsetzen…</translation>
    </message>
    <message>
        <source>Continue an interrupted job from its checkpoints</source>
        <translation>Einen unterbrochenen Lauf ab seinen Sicherungspunkten fortsetzen</translation>
    </message>
    <message>
        <source>Watch the best</source>
        <translation>Bestes zeigen</translation>
    </message>
    <message>
        <source>Each generation&apos;s best network drives the robot in the arena</source>
        <translation>Das beste Netz jeder Generation steuert den Roboter in der Arena</translation>
    </message>
    <message>
        <source>Idle</source>
        <translation>Untätig</translation>
    </message>
    <message>
        <source>Control steps of 30 ms per trial</source>
        <translation>Steuerschritte zu 30 ms je Versuch</translation>
    </message>
    <message>
        <source>A built-in world, or the path of a world file</source>
        <translation>Eine eingebaute Welt oder der Pfad einer Weltdatei</translation>
    </message>
    <message>
        <source>all cores (%1)</source>
        <translation>alle Kerne (%1)</translation>
    </message>
    <message>
        <source>Population</source>
        <translation>Population</translation>
    </message>
    <message>
        <source>Generations</source>
        <translation>Generationen</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>Durchläufe</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <source>Steps per trial</source>
        <translation>Schritte je Versuch</translation>
    </message>
    <message>
        <source>World</source>
        <translation>Welt</translation>
    </message>
    <message>
        <source>Threads</source>
        <translation>Threads</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Output Directory</source>
        <translation>Ausgabeverzeichnis</translation>
    </message>
    <message>
        <source>Output</source>
        <translation>Ausgabe</translation>
    </message>
    <message>
        <source>Fitness coefficients k0..k19</source>
        <translation>Fitness-Koeffizienten k0..k19</translation>
    </message>
    <message>
        <source>value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>weighs</source>
        <translation>gewichtet</translation>
    </message>
    <message>
        <source>Obstacle-avoidance defaults</source>
        <translation>Standardwerte (Hindernisvermeidung)</translation>
    </message>
    <message>
        <source>fitness a_j</source>
        <translation>Fitness a_j</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>Mittel</translation>
    </message>
    <message>
        <source>min</source>
        <translation>Min</translation>
    </message>
    <message>
        <source>mean size</source>
        <translation>mittlere Größe</translation>
    </message>
    <message>
        <source>neurons</source>
        <translation>Neuronen</translation>
    </message>
    <message>
        <source>synapses</source>
        <translation>Synapsen</translation>
    </message>
    <message>
        <source>Load Best into Editor</source>
        <translation>Bestes in den Editor laden</translation>
    </message>
    <message>
        <source>evolution settings</source>
        <translation>Evolutionseinstellungen</translation>
    </message>
    <message>
        <source>Cannot start the evolution</source>
        <translation>Evolution kann nicht gestartet werden</translation>
    </message>
    <message>
        <source>Resume an Evolution Job</source>
        <translation>Einen Evolutionslauf fortsetzen</translation>
    </message>
    <message>
        <source>Cannot resume the job</source>
        <translation>Lauf kann nicht fortgesetzt werden</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Fortsetzen</translation>
    </message>
    <message>
        <source>Running in %1</source>
        <translation>Läuft in %1</translation>
    </message>
    <message>
        <source>Pausing after the evaluation in progress…</source>
        <translation>Pause nach der laufenden Auswertung…</translation>
    </message>
    <message>
        <source>Paused; the job continues from its last checkpoint on Resume.</source>
        <translation>Angehalten; der Lauf setzt bei „Fortsetzen“ am letzten Sicherungspunkt fort.</translation>
    </message>
    <message>
        <source>Stopping…</source>
        <translation>Wird gestoppt…</translation>
    </message>
    <message>
        <source>run %1/%2, generation %3/%4</source>
        <translation>Durchlauf %1/%2, Generation %3/%4</translation>
    </message>
    <message>
        <source>Generation %1: best %2, mean %3, %4 s</source>
        <translation>Generation %1: bestes %2, Mittel %3, %4 s</translation>
    </message>
    <message>
        <source>best of generation %1</source>
        <translation>bestes der Generation %1</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Evolution failed</source>
        <translation>Evolution fehlgeschlagen</translation>
    </message>
    <message>
        <source>Finished; the files are in %1</source>
        <translation>Fertig; die Dateien liegen in %1</translation>
    </message>
    <message>
        <source>Stopped; &quot;Resume a Job…&quot; continues it from %1</source>
        <translation>Gestoppt; „Lauf fortsetzen…“ setzt ihn aus %1 fort</translation>
    </message>
    <message>
        <source>Cannot open the network</source>
        <translation>Netz kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>Aus</translation>
    </message>
    <message>
        <source>Baldwinian</source>
        <translation>Baldwinsch</translation>
    </message>
    <message>
        <source>Lamarckian</source>
        <translation>Lamarckistisch</translation>
    </message>
    <message>
        <source>Plastic synapses are frozen at their baselines (the paper&apos;s condition)</source>
        <translation>Plastische Synapsen bleiben auf ihren Grundwerten eingefroren (die Bedingung des Artikels)</translation>
    </message>
    <message>
        <source>Plastic synapses learn during each trial; what is learned is not inherited</source>
        <translation>Plastische Synapsen lernen in jedem Versuch; das Gelernte wird nicht vererbt</translation>
    </message>
    <message>
        <source>Plastic synapses learn, and the efficacies learned in the last trial become the genome&apos;s baselines</source>
        <translation>Plastische Synapsen lernen, und die im letzten Versuch gelernten Wirksamkeiten werden zu den Grundwerten des Genoms</translation>
    </message>
    <message>
        <source>learning: off</source>
        <translation>Lernen: aus</translation>
    </message>
    <message>
        <source>learning: baldwinian</source>
        <translation>Lernen: baldwinsch</translation>
    </message>
    <message>
        <source>learning: lamarckian</source>
        <translation>Lernen: lamarckistisch</translation>
    </message>
    <message>
        <source>Ontogenetic learning of the plastic synapses during each evaluation</source>
        <translation>Ontogenetisches Lernen der plastischen Synapsen während jeder Auswertung</translation>
    </message>
    <message>
        <source>Learning</source>
        <translation>Lernen</translation>
    </message>
    <message>
        <source>generation of the run</source>
        <translation>Generation des Laufs</translation>
    </message>
    <message>
        <source>mean of runs</source>
        <translation>Mittel der Läufe</translation>
    </message>
    <message>
        <source>the remembered evolution setup</source>
        <translation>die gespeicherte Evolutionseinstellung</translation>
    </message>
    <message>
        <source>The output folder holds files</source>
        <translation>Der Ausgabeordner enthält Dateien</translation>
    </message>
    <message>
        <source>%1 already holds files.</source>
        <translation>%1 enthält bereits Dateien.</translation>
    </message>
    <message>
        <source>Start the job in a new folder beside it, or replace the files with the new job?</source>
        <translation>Den Auftrag in einem neuen Ordner daneben starten oder die Dateien durch den neuen Auftrag ersetzen?</translation>
    </message>
    <message>
        <source>Use a New Folder</source>
        <translation>Neuen Ordner verwenden</translation>
    </message>
    <message>
        <source>Replace the Files</source>
        <translation>Dateien ersetzen</translation>
    </message>
    <message>
        <source>run %1 best</source>
        <translation>Bestes von Lauf %1</translation>
    </message>
    <message>
        <source>neurons (run %1)</source>
        <translation>Neuronen (Lauf %1)</translation>
    </message>
    <message>
        <source>synapses (run %1)</source>
        <translation>Synapsen (Lauf %1)</translation>
    </message>
    <message>
        <source>runs %1–%2</source>
        <translation>Läufe %1–%2</translation>
    </message>
    <message>
        <source>Watch a Job Directory…</source>
        <translation>Auftragsverzeichnis verfolgen…</translation>
    </message>
    <message>
        <source>Follow a job another process writes (a terminal, a cluster): read-only, the charts grow with its files</source>
        <translation>Einen Auftrag verfolgen, den ein anderer Prozess schreibt (ein Terminal, ein Cluster): nur lesend, die Diagramme wachsen mit seinen Dateien</translation>
    </message>
    <message>
        <source>Stop Watching</source>
        <translation>Verfolgen beenden</translation>
    </message>
    <message>
        <source>Watch an Evolution Job Directory</source>
        <translation>Evolutions-Auftragsverzeichnis verfolgen</translation>
    </message>
    <message>
        <source>Cannot watch the job</source>
        <translation>Auftrag kann nicht verfolgt werden</translation>
    </message>
    <message>
        <source>An evolution runs in this workbench: stop it first.</source>
        <translation>In dieser Workbench läuft eine Evolution: zuerst anhalten.</translation>
    </message>
    <message>
        <source>%1 is not a directory.</source>
        <translation>%1 ist kein Verzeichnis.</translation>
    </message>
    <message>
        <source>watching</source>
        <translation>verfolgt</translation>
    </message>
    <message>
        <source>Stopped watching %1 (%2 generations read)</source>
        <translation>Verfolgen von %1 beendet (%2 Generationen gelesen)</translation>
    </message>
    <message>
        <source>Stopped watching %1: %2</source>
        <translation>Verfolgen von %1 beendet: %2</translation>
    </message>
    <message>
        <source>%1 of %2 generations</source>
        <translation>%1 von %2 Generationen</translation>
    </message>
    <message>
        <source>Watching %1 (read-only): no generation written yet</source>
        <translation>Verfolge %1 (nur lesend): noch keine Generation geschrieben</translation>
    </message>
    <message>
        <source>Watching %1 (read-only): run %2, generation %3, best %4</source>
        <translation>Verfolge %1 (nur lesend): Lauf %2, Generation %3, Bester %4</translation>
    </message>
    <message>
        <source>best of generation %1 of run %2</source>
        <translation>Bester der Generation %1 von Lauf %2</translation>
    </message>
</context>
<context>
    <name>arbib::EvolutionSweep</name>
    <message>
        <source>unknown key</source>
        <translation>unbekannter Schlüssel</translation>
    </message>
    <message>
        <source>expected at least one seed</source>
        <translation>mindestens ein Seed erwartet</translation>
    </message>
    <message>
        <source>expected a whole number from 0 to 2^53-1</source>
        <translation>ganze Zahl von 0 bis 2^53-1 erwartet</translation>
    </message>
    <message>
        <source>seed listed twice</source>
        <translation>Seed doppelt aufgeführt</translation>
    </message>
    <message>
        <source>expected at least one configuration</source>
        <translation>mindestens eine Konfiguration erwartet</translation>
    </message>
    <message>
        <source>unknown key (expected name, set)</source>
        <translation>unbekannter Schlüssel (erwartet: name, set)</translation>
    </message>
    <message>
        <source>expected letters, digits, &apos;.&apos;, &apos;_&apos; or &apos;-&apos; (a directory name)</source>
        <translation>Buchstaben, Ziffern, &apos;.&apos;, &apos;_&apos; oder &apos;-&apos; erwartet (ein Verzeichnisname)</translation>
    </message>
    <message>
        <source>name used twice</source>
        <translation>Name doppelt verwendet</translation>
    </message>
    <message>
        <source>already exists and is not empty</source>
        <translation>existiert bereits und ist nicht leer</translation>
    </message>
    <message>
        <source>cannot create the directory</source>
        <translation>Verzeichnis kann nicht angelegt werden</translation>
    </message>
</context>
<context>
    <name>arbib::Export</name>
    <message>
        <source>at synapses[%1].plastic: synapse %2 is plastic (docs/learning.md); the %3 export has no plastic synapse of this model and writes nothing rather than a different network</source>
        <translation>bei synapses[%1].plastic: Synapse %2 ist plastisch (docs/learning.md); der %3-Export hat keine plastische Synapse dieses Modells und schreibt lieber nichts als ein anderes Netz</translation>
    </message>
    <message>
        <source>at synapses[%1].post_synapse: synapse %2 is facilitatory (synapse on synapse %3, docs/learning.md); the %4 export cannot represent a synapse onto a synapse and writes nothing rather than a different network</source>
        <translation>bei synapses[%1].post_synapse: Synapse %2 ist fazilitierend (Synapse auf Synapse %3, docs/learning.md); der %4-Export kann keine Synapse auf eine Synapse darstellen und schreibt lieber nichts als ein anderes Netz</translation>
    </message>
</context>
<context>
    <name>arbib::Files</name>
    <message>
        <source>cannot open for writing: %1</source>
        <translation>kann nicht zum Schreiben geöffnet werden: %1</translation>
    </message>
    <message>
        <source>write failed: %1</source>
        <translation>Schreiben fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>could not be saved: %1</source>
        <translation>konnte nicht gespeichert werden: %1</translation>
    </message>
    <message>
        <source>cannot open: %1</source>
        <translation>kann nicht geöffnet werden: %1</translation>
    </message>
    <message>
        <source>file is %1 bytes, larger than the %2-byte limit</source>
        <translation>die Datei hat %1 Bytes, mehr als die Grenze von %2 Bytes</translation>
    </message>
    <message>
        <source>cannot remove this left-over temporary file</source>
        <translation>diese von einem abgebrochenen Schreibvorgang übrig gebliebene temporäre Datei kann nicht entfernt werden</translation>
    </message>
</context>
<context>
    <name>arbib::GenerationListModel</name>
    <message>
        <source>run %1, generation %2: best %3</source>
        <translation>Durchlauf %1, Generation %2: bestes %3</translation>
    </message>
</context>
<context>
    <name>arbib::HelpDialogs</name>
    <message>
        <source>ARBIB Workbench user guide</source>
        <translation>ARBIB Workbench – Benutzerhandbuch</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Keyboard shortcuts&lt;/h3&gt;&lt;p&gt;They work wherever the focus is in the window; in a text or number field Ctrl+Z first commits what was typed, then undoes it. In the network diagram: Ctrl+wheel zooms, Delete removes the selection.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Tastenkürzel&lt;/h3&gt;&lt;p&gt;Sie wirken überall im Fenster, wo der Fokus auch ist; in einem Text- oder Zahlenfeld übernimmt Strg+Z zuerst das Getippte und macht es dann rückgängig. Im Netzdiagramm: Strg+Mausrad zoomt, Entf löscht die Auswahl.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <source>Getting started</source>
        <translation>Erste Schritte</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Getting started&lt;/h3&gt;&lt;ol&gt;&lt;li&gt;&lt;b&gt;Start&lt;/b&gt; (Space) runs the example network, French &amp;amp; Damper&apos;s Figure 2, in the arena: watch the robot, the spikes in the Plots dock and the neurons flashing in the Network dock.&lt;/li&gt;&lt;li&gt;Edit the network while it runs: drag from one neuron to another to connect them, select a synapse to change its weight, right-click for more. Every edit is undoable (Ctrl+Z) and the plots mark it on their time axis.&lt;/li&gt;&lt;li&gt;Edit the world with the World Editor toolbar, or choose another built-in world.&lt;/li&gt;&lt;li&gt;Evolve networks in the Evolution dock (tabbed with the plots): Start, then tick &lt;i&gt;Watch the best&lt;/i&gt; to see each generation&apos;s best drive the robot.&lt;/li&gt;&lt;li&gt;With a Khepera or an e-puck on a serial port, switch from Simulated Robot to Real Robot.&lt;/li&gt;&lt;/ol&gt;&lt;p&gt;Help &amp;gt; User Guide has the whole story; Help &amp;gt; Keyboard Shortcuts lists the keys.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Erste Schritte&lt;/h3&gt;&lt;ol&gt;&lt;li&gt;&lt;b&gt;Start&lt;/b&gt; (Leertaste) lässt das Beispielnetz, Abbildung 2 von French &amp;amp; Damper, in der Arena laufen: Beobachten Sie den Roboter, die Spikes im Dock Diagramme und die aufleuchtenden Neuronen im Dock Netz.&lt;/li&gt;&lt;li&gt;Bearbeiten Sie das Netz, während es läuft: Ziehen Sie von einem Neuron zu einem anderen, um sie zu verbinden, wählen Sie eine Synapse, um ihr Gewicht zu ändern, Rechtsklick für mehr. Jede Änderung lässt sich rückgängig machen (Strg+Z), und die Diagramme markieren sie auf ihrer Zeitachse.&lt;/li&gt;&lt;li&gt;Bearbeiten Sie die Welt mit der Werkzeugleiste des Welteditors, oder wählen Sie eine andere eingebaute Welt.&lt;/li&gt;&lt;li&gt;Entwickeln Sie Netze im Dock Evolution (als Reiter neben den Diagrammen): Start, dann &lt;i&gt;Bestes zeigen&lt;/i&gt; ankreuzen, um das Beste jeder Generation den Roboter fahren zu sehen.&lt;/li&gt;&lt;li&gt;Mit einem Khepera oder einem e-puck an einer seriellen Schnittstelle wechseln Sie von Simulierter Roboter zu Echter Roboter.&lt;/li&gt;&lt;/ol&gt;&lt;p&gt;Hilfe &amp;gt; Benutzerhandbuch erklärt alles; Hilfe &amp;gt; Tastenkürzel listet die Tasten.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>arbib::JobDirectoryFollower</name>
    <message>
        <source>the line at byte %1 is not a statistics row: &quot;%2&quot;</source>
        <translation>die Zeile bei Byte %1 ist keine Statistikzeile: &quot;%2&quot;</translation>
    </message>
</context>
<context>
    <name>arbib::JsonReader</name>
    <message>
        <source>a boolean</source>
        <translation>ein Wahrheitswert</translation>
    </message>
    <message>
        <source>a number</source>
        <translation>eine Zahl</translation>
    </message>
    <message>
        <source>a string</source>
        <translation>eine Zeichenkette</translation>
    </message>
    <message>
        <source>an array</source>
        <translation>ein Array</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>ein Objekt</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>nichts</translation>
    </message>
    <message>
        <source>at %1: %2</source>
        <translation>bei %1: %2</translation>
    </message>
    <message>
        <source>invalid JSON at line %1, column %2: %3</source>
        <translation>ungültiges JSON in Zeile %1, Spalte %2: %3</translation>
    </message>
    <message>
        <source>expected a JSON object at the top level</source>
        <translation>erwartet wird ein JSON-Objekt auf oberster Ebene</translation>
    </message>
    <message>
        <source>expected &quot;%1&quot;, found %2</source>
        <translation>erwartet wird &quot;%1&quot;, gefunden %2</translation>
    </message>
    <message>
        <source>format version %1 is newer than this program reads (up to %2)</source>
        <translation>die Formatversion %1 ist neuer als die, die dieses Programm liest (bis %2)</translation>
    </message>
    <message>
        <source>expected an object, found %1</source>
        <translation>erwartet wird ein Objekt, gefunden %1</translation>
    </message>
    <message>
        <source>expected an array, found %1</source>
        <translation>erwartet wird ein Array, gefunden %1</translation>
    </message>
    <message>
        <source>%1 entries, more than the limit of %2</source>
        <translation>%1 Einträge, mehr als die Grenze von %2</translation>
    </message>
    <message>
        <source>expected a number, found %1</source>
        <translation>erwartet wird eine Zahl, gefunden %1</translation>
    </message>
    <message>
        <source>expected a finite number</source>
        <translation>erwartet wird eine endliche Zahl</translation>
    </message>
    <message>
        <source>%1 is out of range [%2, %3]</source>
        <translation>%1 liegt außerhalb des Bereichs [%2, %3]</translation>
    </message>
    <message>
        <source>expected a whole number, found %1</source>
        <translation>erwartet wird eine ganze Zahl, gefunden %1</translation>
    </message>
    <message>
        <source>expected a string, found %1</source>
        <translation>erwartet wird eine Zeichenkette, gefunden %1</translation>
    </message>
    <message>
        <source>expected true or false, found %1</source>
        <translation>erwartet wird true oder false, gefunden %1</translation>
    </message>
</context>
<context>
    <name>arbib::LivePlots</name>
    <message>
        <source>time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>neuron</source>
        <translation>Neuron</translation>
    </message>
    <message>
        <source>V (mV)</source>
        <translation>V (mV)</translation>
    </message>
    <message>
        <source>sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>Window</source>
        <translation>Fenster</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Traced Neurons</source>
        <translation>Gezeigte Neuronen</translation>
    </message>
    <message>
        <source>Sensors</source>
        <translation>Sensoren</translation>
    </message>
    <message>
        <source>IR proximity</source>
        <translation>IR-Nähe</translation>
    </message>
    <message>
        <source>Ambient light</source>
        <translation>Umgebungslicht</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Exportieren…</translation>
    </message>
    <message>
        <source>Save the plots as PNG or PDF</source>
        <translation>Die Diagramme als PNG oder PDF speichern</translation>
    </message>
    <message>
        <source>wheel (mm/s)</source>
        <translation>Rad (mm/s)</translation>
    </message>
    <message>
        <source>left wheel</source>
        <translation>linkes Rad</translation>
    </message>
    <message>
        <source>right wheel</source>
        <translation>rechtes Rad</translation>
    </message>
    <message>
        <source>%1 (#%2)</source>
        <translation>%1 (Nr. %2)</translation>
    </message>
    <message>
        <source>IR (0..1023)</source>
        <translation>IR (0..1023)</translation>
    </message>
    <message>
        <source>light (raw)</source>
        <translation>Licht (roh)</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>ARBIB live plots</source>
        <translation>ARBIB-Live-Diagramme</translation>
    </message>
    <message>
        <source>Export Plots</source>
        <translation>Diagramme exportieren</translation>
    </message>
    <message>
        <source>PDF documents (*.pdf);;PNG pictures (*.png)</source>
        <translation>PDF-Dokumente (*.pdf);;PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <source>Cannot export the plots</source>
        <translation>Diagramme können nicht exportiert werden</translation>
    </message>
    <message>
        <source>efficacy (mV)</source>
        <translation>Wirksamkeit (mV)</translation>
    </message>
    <message>
        <source>Plotted Synapses</source>
        <translation>Gezeigte Synapsen</translation>
    </message>
    <message>
        <source>The plastic synapses whose efficacy is plotted</source>
        <translation>Die plastischen Synapsen, deren Wirksamkeit gezeigt wird</translation>
    </message>
    <message>
        <source>inv</source>
        <translation>inv</translation>
    </message>
    <message>
        <source>dir</source>
        <translation>dir</translation>
    </message>
    <message>
        <source>%1 (removed)</source>
        <translation>%1 (entfernt)</translation>
    </message>
</context>
<context>
    <name>arbib::MainWindow</name>
    <message>
        <source>(unnamed world)</source>
        <translation>(unbenannte Welt)</translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation>&amp;Starten</translation>
    </message>
    <message>
        <source>Start or pause the simulation (Space)</source>
        <translation>Simulation starten oder anhalten (Leertaste)</translation>
    </message>
    <message>
        <source>S&amp;tep</source>
        <translation>&amp;Schritt</translation>
    </message>
    <message>
        <source>Advance one control step (.)</source>
        <translation>Einen Steuerschritt weiter (.)</translation>
    </message>
    <message>
        <source>&amp;Reset</source>
        <translation>&amp;Zurücksetzen</translation>
    </message>
    <message>
        <source>Robot back to the start, network at rest, counters to zero (Ctrl+R)</source>
        <translation>Roboter zurück zum Start, Netz in Ruhe, Zähler auf null (Strg+R)</translation>
    </message>
    <message>
        <source>Open &amp;Network...</source>
        <translation>&amp;Netz öffnen…</translation>
    </message>
    <message>
        <source>Open &amp;World...</source>
        <translation>&amp;Welt öffnen…</translation>
    </message>
    <message>
        <source>Open an ARBIB world (.json) or import a Khepera Simulator world (.world)</source>
        <translation>Eine ARBIB-Welt (.json) öffnen oder eine Khepera-Simulator-Welt (.world) importieren</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Fit to Window</source>
        <translation>An &amp;Fenster anpassen</translation>
    </message>
    <message>
        <source>Show &amp;Trail</source>
        <translation>&amp;Spur anzeigen</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>New &amp;World</source>
        <translation>Neue &amp;Welt</translation>
    </message>
    <message>
        <source>Save World</source>
        <translation>Welt speichern</translation>
    </message>
    <message>
        <source>Save World As…</source>
        <translation>Welt speichern unter…</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>Automatic &amp;Layout of the Diagram</source>
        <translation>Automatische &amp;Anordnung des Diagramms</translation>
    </message>
    <message>
        <source>&amp;Simulation</source>
        <translation>&amp;Simulation</translation>
    </message>
    <message>
        <source>&amp;World</source>
        <translation>&amp;Welt</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About ARBIB Workbench</source>
        <translation>&amp;Über ARBIB Workbench</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>System Default</source>
        <translation>Systemsprache</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
    <message>
        <source>The language changes when the workbench is restarted.</source>
        <translation>Die Sprache ändert sich beim nächsten Start.</translation>
    </message>
    <message>
        <source>Simulation</source>
        <translation>Simulation</translation>
    </message>
    <message>
        <source> Speed </source>
        <translation> Geschwindigkeit </translation>
    </message>
    <message>
        <source>Simulated time per wall-clock second</source>
        <translation>Simulierte Zeit je echter Sekunde</translation>
    </message>
    <message>
        <source>Real time ×1</source>
        <translation>Echtzeit ×1</translation>
    </message>
    <message>
        <source>×2</source>
        <translation>×2</translation>
    </message>
    <message>
        <source>×5</source>
        <translation>×5</translation>
    </message>
    <message>
        <source>×10</source>
        <translation>×10</translation>
    </message>
    <message>
        <source>×50</source>
        <translation>×50</translation>
    </message>
    <message>
        <source>As fast as possible</source>
        <translation>So schnell wie möglich</translation>
    </message>
    <message>
        <source> World </source>
        <translation> Welt </translation>
    </message>
    <message>
        <source>Built-in worlds, and the world files opened so far</source>
        <translation>Eingebaute Welten und bisher geöffnete Weltdateien</translation>
    </message>
    <message>
        <source>World Editor</source>
        <translation>Welteditor</translation>
    </message>
    <message>
        <source>Evolution</source>
        <translation>Evolution</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>Network</source>
        <translation>Netz</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Diagramme</translation>
    </message>
    <message>
        <source>Running: the edited network</source>
        <translation>Läuft: das bearbeitete Netz</translation>
    </message>
    <message>
        <source>Running: %1</source>
        <translation>Läuft: %1</translation>
    </message>
    <message>
        <source>Network loaded from %1</source>
        <translation>Netz aus %1 geladen</translation>
    </message>
    <message>
        <source>Cannot open the network</source>
        <translation>Netz kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Cannot open the world</source>
        <translation>Welt kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>untitled</source>
        <translation>unbenannt</translation>
    </message>
    <message>
        <source>Cannot save the world</source>
        <translation>Welt kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>ARBIB worlds (*.json)</source>
        <translation>ARBIB-Welten (*.json)</translation>
    </message>
    <message>
        <source>Sensors: Distance</source>
        <translation>Sensoren: Abstand</translation>
    </message>
    <message>
        <source>Sensors: Light</source>
        <translation>Sensoren: Licht</translation>
    </message>
    <message>
        <source>Sensors: None</source>
        <translation>Sensoren: keine</translation>
    </message>
    <message>
        <source>What the labels around the robot show: IR distance, ambient light or nothing (D)</source>
        <translation>Was die Beschriftungen um den Roboter zeigen: IR-Abstand, Umgebungslicht oder nichts (D)</translation>
    </message>
    <message>
        <source>Open Network</source>
        <translation>Netz öffnen</translation>
    </message>
    <message>
        <source>ARBIB networks (*.json);;All files (*)</source>
        <translation>ARBIB-Netze (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Open World</source>
        <translation>Welt öffnen</translation>
    </message>
    <message>
        <source>Worlds (*.json *.world);;ARBIB worlds (*.json);;Khepera Simulator worlds (*.world);;All files (*)</source>
        <translation>Welten (*.json *.world);;ARBIB-Welten (*.json);;Khepera-Simulator-Welten (*.world);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Step %1</source>
        <translation>Schritt %1</translation>
    </message>
    <message>
        <source>t = %1 s</source>
        <translation>t = %1 s</translation>
    </message>
    <message>
        <source>Collisions: %1 steps (touching)</source>
        <translation>Kollisionen: %1 Schritte (Berührung)</translation>
    </message>
    <message>
        <source>Collisions: %1 steps</source>
        <translation>Kollisionen: %1 Schritte</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>Läuft</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Angehalten</translation>
    </message>
    <message>
        <source>ARBIB Workbench</source>
        <translation>ARBIB Workbench</translation>
    </message>
    <message>
        <source> — world %1</source>
        <translation> — Welt %1</translation>
    </message>
    <message>
        <source> — network %1</source>
        <translation> — Netz %1</translation>
    </message>
    <message>
        <source>Network: %1</source>
        <translation>Netz: %1</translation>
    </message>
    <message>
        <source>World: %1</source>
        <translation>Welt: %1</translation>
    </message>
    <message>
        <source>Unsaved network</source>
        <translation>Ungespeichertes Netz</translation>
    </message>
    <message>
        <source>About ARBIB Workbench</source>
        <translation>Über ARBIB Workbench</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;ARBIB Workbench&lt;/b&gt; %1&lt;/p&gt;&lt;p&gt;Evolves, runs and shows spiking nervous systems for a simulated Khepera robot, after French &amp;amp; Damper, GECCO 2001, in the spirit of Michel&apos;s Khepera Simulator.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;ARBIB Workbench&lt;/b&gt; %1&lt;/p&gt;&lt;p&gt;Entwickelt, startet und zeigt Nervensysteme aus spikenden Neuronen für einen simulierten Khepera-Roboter, nach French &amp;amp; Damper, GECCO 2001, im Geist von Michels Khepera Simulator.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>St&amp;op</source>
        <translation>Sto&amp;pp</translation>
    </message>
    <message>
        <source>End the run: the real robot stops (D,0,0) and the next Start is a new run from the start pose; the simulation pauses and resets</source>
        <translation>Den Lauf beenden: der echte Roboter hält an (D,0,0) und der nächste Start beginnt einen neuen Lauf an der Startpose; die Simulation pausiert und wird zurückgesetzt</translation>
    </message>
    <message>
        <source>The network drives the simulated Khepera in the arena</source>
        <translation>Das Netz steuert den simulierten Khepera in der Arena</translation>
    </message>
    <message>
        <source>The network drives a real Khepera over its serial link (the last connection settings, or the connection dialog)</source>
        <translation>Das Netz steuert einen echten Khepera über seine serielle Verbindung (die letzten Verbindungseinstellungen oder der Verbindungsdialog)</translation>
    </message>
    <message>
        <source>&amp;Connection…</source>
        <translation>&amp;Verbindung…</translation>
    </message>
    <message>
        <source>Serial port and baud rate of the real Khepera</source>
        <translation>Serielle Schnittstelle und Baudrate des echten Khepera</translation>
    </message>
    <message>
        <source>&amp;Robot</source>
        <translation>&amp;Roboter</translation>
    </message>
    <message>
        <source>The network has unsaved changes. Save them first?</source>
        <translation>Das Netz hat ungespeicherte Änderungen. Zuerst speichern?</translation>
    </message>
    <message>
        <source>Unsaved world</source>
        <translation>Ungespeicherte Welt</translation>
    </message>
    <message>
        <source>The world has unsaved changes. Save them first?</source>
        <translation>Die Welt hat ungespeicherte Änderungen. Zuerst speichern?</translation>
    </message>
    <message>
        <source>Start or pause the real robot (Space); pausing stops its motors</source>
        <translation>Den echten Roboter starten oder pausieren (Leertaste); die Pause hält seine Motoren an</translation>
    </message>
    <message>
        <source>Simulated Khepera</source>
        <translation>Simulierter Khepera</translation>
    </message>
    <message>
        <source>Real Khepera: connected, %1 Hz, %2</source>
        <translation>Echter Khepera: verbunden, %1 Hz, %2</translation>
    </message>
    <message>
        <source>Real Khepera: connected, %1</source>
        <translation>Echter Khepera: verbunden, %1</translation>
    </message>
    <message>
        <source>Real Khepera: connecting to %1…</source>
        <translation>Echter Khepera: verbinde mit %1…</translation>
    </message>
    <message>
        <source>Real Khepera: disconnected</source>
        <translation>Echter Khepera: getrennt</translation>
    </message>
    <message>
        <source>Real Khepera: disconnected; error: %1</source>
        <translation>Echter Khepera: getrennt; Fehler: %1</translation>
    </message>
    <message>
        <source>; last error: %1</source>
        <translation>; letzter Fehler: %1</translation>
    </message>
    <message>
        <source>Collisions: not measured on the real robot</source>
        <translation>Kollisionen: am echten Roboter nicht gemessen</translation>
    </message>
    <message>
        <source>Real Khepera not connected: %1</source>
        <translation>Echter Khepera nicht verbunden: %1</translation>
    </message>
    <message>
        <source>&amp;Contact Model</source>
        <translation>&amp;Kontaktmodell</translation>
    </message>
    <message>
        <source>&amp;KSim (front hit stops, side hit pushes back)</source>
        <translation>&amp;KSim (Frontalstoß hält an, seitlicher Stoß schiebt zurück)</translation>
    </message>
    <message>
        <source>&amp;Friction (Coulomb)</source>
        <translation>&amp;Reibung (Coulomb)</translation>
    </message>
    <message>
        <source>&amp;Slide (frictionless, earlier releases)</source>
        <translation>&amp;Gleiten (reibungsfrei, frühere Versionen)</translation>
    </message>
    <message>
        <source>Reset &amp;Learning</source>
        <translation>&amp;Lernen zurücksetzen</translation>
    </message>
    <message>
        <source>Plastic synapses back to their baselines; the robot keeps its place and the run goes on</source>
        <translation>Plastische Synapsen zurück auf ihren Grundwert; der Roboter bleibt, wo er ist, und der Lauf geht weiter</translation>
    </message>
    <message>
        <source>Learning reset: the plastic synapses are back at their baselines</source>
        <translation>Lernen zurückgesetzt: die plastischen Synapsen sind wieder auf ihrem Grundwert</translation>
    </message>
    <message>
        <source>The diagram shows the watched best, read-only: Show Edited Network first</source>
        <translation>Das Diagramm zeigt das beobachtete Beste, schreibgeschützt: zuerst „Bearbeitetes Netz zeigen“</translation>
    </message>
    <message>
        <source>&amp;User Guide</source>
        <translation>&amp;Benutzerhandbuch</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <source>&amp;Getting Started</source>
        <translation>&amp;Erste Schritte</translation>
    </message>
    <message>
        <source>Undo %1</source>
        <translation>Rückgängig: %1</translation>
    </message>
    <message>
        <source>Redo %1</source>
        <translation>Wiederholen: %1</translation>
    </message>
    <message>
        <source>The real Khepera runs the edited network: switch to Simulated to watch %1</source>
        <translation>Die echte Khepera führt das bearbeitete Netz aus: Wechseln Sie zu Simuliert, um %1 zu beobachten</translation>
    </message>
    <message>
        <source>Watching %1: the simulated robot runs it (Pause stops it; an edit of the network, or Show Edited Network, returns to the edited one)</source>
        <translation>%1 wird beobachtet: Der simulierte Roboter führt es aus (Pause hält ihn an; eine Änderung des Netzes oder „Bearbeitetes Netz zeigen“ kehrt zum bearbeiteten Netz zurück)</translation>
    </message>
    <message>
        <source>%1 loaded into the editor</source>
        <translation>%1 in den Editor geladen</translation>
    </message>
    <message>
        <source>Robot &amp;Body</source>
        <translation>Roboter&amp;körper</translation>
    </message>
    <message>
        <source>&amp;Khepera (55 mm, the paper&apos;s robot)</source>
        <translation>&amp;Khepera (55 mm, der Roboter des Artikels)</translation>
    </message>
    <message>
        <source>&amp;e-puck (74 mm, sensors mapped to the Khepera&apos;s)</source>
        <translation>&amp;e-puck (74 mm, Sensoren auf die des Khepera abgebildet)</translation>
    </message>
    <message>
        <source>Si&amp;mulated Robot</source>
        <translation>Si&amp;mulierter Roboter</translation>
    </message>
    <message>
        <source>Re&amp;al Robot</source>
        <translation>Ech&amp;ter Roboter</translation>
    </message>
    <message>
        <source>Real e-puck not connected: %1</source>
        <translation>Echter e-puck nicht verbunden: %1</translation>
    </message>
    <message>
        <source>Simulated e-puck</source>
        <translation>Simulierter e-puck</translation>
    </message>
    <message>
        <source>Real e-puck: connected, %1 Hz, %2</source>
        <translation>Echter e-puck: verbunden, %1 Hz, %2</translation>
    </message>
    <message>
        <source>Real e-puck: connected, %1</source>
        <translation>Echter e-puck: verbunden, %1</translation>
    </message>
    <message>
        <source>Real e-puck: connecting to %1…</source>
        <translation>Echter e-puck: verbinde mit %1…</translation>
    </message>
    <message>
        <source>Real e-puck: disconnected</source>
        <translation>Echter e-puck: getrennt</translation>
    </message>
    <message>
        <source>Real e-puck: disconnected; error: %1</source>
        <translation>Echter e-puck: getrennt; Fehler: %1</translation>
    </message>
</context>
<context>
    <name>arbib::MichelWorld</name>
    <message>
        <source>line %1: %2</source>
        <translation>Zeile %1: %2</translation>
    </message>
    <message>
        <source>unexpected end of file, expected %1</source>
        <translation>unerwartetes Dateiende, erwartet: %1</translation>
    </message>
    <message>
        <source>expected &apos;,&apos; after %1</source>
        <translation>&apos;,&apos; erwartet nach %1</translation>
    </message>
    <message>
        <source>expected an integer %1, found &quot;%2&quot;</source>
        <translation>ganze Zahl erwartet für %1, gefunden &quot;%2&quot;</translation>
    </message>
    <message>
        <source>expected a number %1, found &quot;%2&quot;</source>
        <translation>Zahl erwartet für %1, gefunden &quot;%2&quot;</translation>
    </message>
    <message>
        <source>the header line &quot;obj,type&quot;</source>
        <translation>die Kopfzeile &quot;obj,type&quot;</translation>
    </message>
    <message>
        <source>expected the header &quot;obj,type&quot; (two integers)</source>
        <translation>erwartet wird die Kopfzeile &quot;obj,type&quot; (zwei ganze Zahlen)</translation>
    </message>
    <message>
        <source>obj flag</source>
        <translation>Kennzeichen obj</translation>
    </message>
    <message>
        <source>selected object type</source>
        <translation>ausgewählter Objekttyp</translation>
    </message>
    <message>
        <source>obj flag must be 0 or 1</source>
        <translation>das Kennzeichen obj muss 0 oder 1 sein</translation>
    </message>
    <message>
        <source>an object type name</source>
        <translation>ein Objekttypname</translation>
    </message>
    <message>
        <source>expected the object type name &quot;%1&quot; (KSim names its types brick, lamp, cork, in this order), found &quot;%2&quot;</source>
        <translation>erwartet wird der Objekttypname &quot;%1&quot; (KSim nennt seine Typen brick, lamp, cork in dieser Reihenfolge), gefunden &quot;%2&quot;</translation>
    </message>
    <message>
        <source>an object type angle</source>
        <translation>ein Objekttypwinkel</translation>
    </message>
    <message>
        <source>object type angle</source>
        <translation>Objekttypwinkel</translation>
    </message>
    <message>
        <source>a bitmap word</source>
        <translation>ein Bitmap-Wort</translation>
    </message>
    <message>
        <source>bitmap word %1 of 8000: expected up to 16 hex digits, found &quot;%2&quot;</source>
        <translation>Bitmap-Wort %1 von 8000: erwartet werden bis zu 16 Hexadezimalziffern, gefunden &quot;%2&quot;</translation>
    </message>
    <message>
        <source>unexpected content after the bitmap (obj flag is 0)</source>
        <translation>unerwarteter Inhalt nach der Bitmap (Kennzeichen obj ist 0)</translation>
    </message>
    <message>
        <source>unexpected end of file, expected an object line</source>
        <translation>unerwartetes Dateiende, erwartet wird eine Objektzeile</translation>
    </message>
    <message>
        <source>an object line</source>
        <translation>eine Objektzeile</translation>
    </message>
    <message>
        <source>expected an object line &quot;type,x,y,alpha,hasNext&quot;, found &quot;%1&quot;</source>
        <translation>erwartet wird eine Objektzeile &quot;type,x,y,alpha,hasNext&quot;, gefunden &quot;%1&quot;</translation>
    </message>
    <message>
        <source>object type</source>
        <translation>Objekttyp</translation>
    </message>
    <message>
        <source>object type %1 is not 0 (brick), 1 (lamp on), 2 (cork) or 3 (lamp off)</source>
        <translation>Objekttyp %1 ist weder 0 (Ziegel), 1 (Lampe an), 2 (Korken) noch 3 (Lampe aus)</translation>
    </message>
    <message>
        <source>x (mm)</source>
        <translation>x (mm)</translation>
    </message>
    <message>
        <source>y (mm)</source>
        <translation>y (mm)</translation>
    </message>
    <message>
        <source>alpha (degrees)</source>
        <translation>alpha (Grad)</translation>
    </message>
    <message>
        <source>hasNext flag</source>
        <translation>Kennzeichen hasNext</translation>
    </message>
    <message>
        <source>hasNext must be 0 or 1</source>
        <translation>hasNext muss 0 oder 1 sein</translation>
    </message>
    <message>
        <source>%1 at (%2, %3) mm is not inside the 1000 x 1000 mm world</source>
        <translation>%1 bei (%2, %3) mm liegt nicht in der Welt von 1000 x 1000 mm</translation>
    </message>
    <message>
        <source>unexpected content after the last object (hasNext = 0)</source>
        <translation>unerwarteter Inhalt nach dem letzten Objekt (hasNext = 0)</translation>
    </message>
    <message>
        <source>%1 objects (%2 rectangles of set bitmap pixels, %3 object lines), more than the limit of %4</source>
        <translation>%1 Objekte (%2 Rechtecke aus gesetzten Bitmap-Pixeln, %3 Objektzeilen), mehr als die Grenze von %4</translation>
    </message>
</context>
<context>
    <name>arbib::Network</name>
    <message>
        <source>%1 neurons, more than the limit of %2</source>
        <translation>%1 Neuronen, mehr als die Grenze von %2</translation>
    </message>
    <message>
        <source>%1 synapses, more than the limit of %2</source>
        <translation>%1 Synapsen, mehr als die Grenze von %2</translation>
    </message>
    <message>
        <source>neuron %1: id out of range</source>
        <translation>Neuron %1: ID außerhalb des Bereichs</translation>
    </message>
    <message>
        <source>neuron %1: duplicate id</source>
        <translation>Neuron %1: doppelte ID</translation>
    </message>
    <message>
        <source>neuron %1: potential not finite or beyond +-%2 mV</source>
        <translation>Neuron %1: Potential nicht endlich oder jenseits von ±%2 mV</translation>
    </message>
    <message>
        <source>neuron %1: threshold must be above the reset potential</source>
        <translation>Neuron %1: die Schwelle muss über dem Rücksetzpotential liegen</translation>
    </message>
    <message>
        <source>neuron %1: tau_m must be in (0, %2] ms</source>
        <translation>Neuron %1: tau_m muss in (0, %2] ms liegen</translation>
    </message>
    <message>
        <source>neuron %1: t_ref must be in [0, %2] ms</source>
        <translation>Neuron %1: t_ref muss in [0, %2] ms liegen</translation>
    </message>
    <message>
        <source>neuron %1: sensor gain must be in [0, %2] mV</source>
        <translation>Neuron %1: die Sensorverstärkung muss in [0, %2] mV liegen</translation>
    </message>
    <message>
        <source>neuron %1: sensor position must be 0..7</source>
        <translation>Neuron %1: die Sensorposition muss 0..7 sein</translation>
    </message>
    <message>
        <source>neuron %1: a bump sensory neuron has sensor position 0</source>
        <translation>Neuron %1: ein Kontakt-Sinnesneuron hat die Sensorposition 0</translation>
    </message>
    <message>
        <source>neuron %1: diagram position not finite</source>
        <translation>Neuron %1: Diagrammposition nicht endlich</translation>
    </message>
    <message>
        <source>synapse %1: id out of range</source>
        <translation>Synapse %1: ID außerhalb des Bereichs</translation>
    </message>
    <message>
        <source>synapse %1: presynaptic neuron %2 does not exist</source>
        <translation>Synapse %1: das präsynaptische Neuron %2 existiert nicht</translation>
    </message>
    <message>
        <source>synapse %1: targets both a neuron and a synapse</source>
        <translation>Synapse %1: zielt zugleich auf ein Neuron und eine Synapse</translation>
    </message>
    <message>
        <source>synapse %1: target synapse %2 does not precede it</source>
        <translation>Synapse %1: die Zielsynapse %2 steht nicht vor ihr</translation>
    </message>
    <message>
        <source>synapse %1: postsynaptic neuron %2 does not exist</source>
        <translation>Synapse %1: das postsynaptische Neuron %2 existiert nicht</translation>
    </message>
    <message>
        <source>synapse %1: duplicate id</source>
        <translation>Synapse %1: doppelte ID</translation>
    </message>
    <message>
        <source>synapse %1: weight not finite or beyond +-%2 mV</source>
        <translation>Synapse %1: Gewicht nicht endlich oder jenseits von ±%2 mV</translation>
    </message>
    <message>
        <source>synapse %1: delay must be 1..%2 steps</source>
        <translation>Synapse %1: die Verzögerung muss 1..%2 Schritte betragen</translation>
    </message>
    <message>
        <source>synapse %1: a facilitatory synapse cannot be plastic</source>
        <translation>Synapse %1: eine fazilitierende Synapse kann nicht plastisch sein</translation>
    </message>
    <message>
        <source>synapse %1: habituation must be in [0, 1]</source>
        <translation>Synapse %1: die Habituation muss in [0, 1] liegen</translation>
    </message>
    <message>
        <source>recovery</source>
        <translation>Erholung</translation>
    </message>
    <message>
        <source>associative tau</source>
        <translation>assoziatives Tau</translation>
    </message>
    <message>
        <source>synapse %1: %2 time constant must be in (0, %3] ms</source>
        <translation>Synapse %1: die Zeitkonstante (%2) muss in (0, %3] ms liegen</translation>
    </message>
    <message>
        <source>synapse %1: pairing window must be in [0, %2] ms</source>
        <translation>Synapse %1: das Paarungsfenster muss in [0, %2] ms liegen</translation>
    </message>
    <message>
        <source>synapse %1: associative gain must be in [0, %2]</source>
        <translation>Synapse %1: die assoziative Verstärkung muss in [0, %2] liegen</translation>
    </message>
    <message>
        <source>synapse %1: baseline %2 mV must lie within the efficacy bounds [%3, %4] mV (each within +-%5 mV)</source>
        <translation>Synapse %1: der Grundwert %2 mV muss innerhalb der Wirksamkeitsgrenzen [%3, %4] mV liegen (jede innerhalb ±%5 mV)</translation>
    </message>
    <message>
        <source>synapse %1: target synapse %2 is itself facilitatory (facilitation of a facilitatory synapse is not supported)</source>
        <translation>Synapse %1: die Zielsynapse %2 ist selbst fazilitierend (die Fazilitation einer fazilitierenden Synapse wird nicht unterstützt)</translation>
    </message>
    <message>
        <source>synapse %1: target synapse %2 is not plastic</source>
        <translation>Synapse %1: die Zielsynapse %2 ist nicht plastisch</translation>
    </message>
    <message>
        <source>synapse %1: a facilitatory weight must be &gt;= 0 mV</source>
        <translation>Synapse %1: ein fazilitierendes Gewicht muss &gt;= 0 mV sein</translation>
    </message>
    <message>
        <source>motor trace tau must be in (0, %1] ms</source>
        <translation>das Tau der Motorspur muss in (0, %1] ms liegen</translation>
    </message>
    <message>
        <source>motor gain must be in [0, %1]</source>
        <translation>die Motorverstärkung muss in [0, %1] liegen</translation>
    </message>
    <message>
        <source>next neuron id %1 must be above the largest neuron id %2</source>
        <translation>die nächste Neuron-ID %1 muss größer als die größte Neuron-ID %2 sein</translation>
    </message>
    <message>
        <source>next synapse id %1 must be above the largest synapse id %2</source>
        <translation>die nächste Synapsen-ID %1 muss größer als die größte Synapsen-ID %2 sein</translation>
    </message>
</context>
<context>
    <name>arbib::NetworkCommands</name>
    <message>
        <source>Add %1 neuron</source>
        <translation>Neuron (%1) hinzufügen</translation>
    </message>
    <message>
        <source>Connect %1 to %2</source>
        <translation>%1 mit %2 verbinden</translation>
    </message>
    <message>
        <source>Delete synapse %1</source>
        <translation>Synapse %1 löschen</translation>
    </message>
    <message>
        <source>Delete neuron %1</source>
        <translation>Neuron %1 löschen</translation>
    </message>
    <message>
        <source>Delete %1 items</source>
        <translation>%1 Elemente löschen</translation>
    </message>
    <message>
        <source>Edit neuron %1</source>
        <translation>Neuron %1 bearbeiten</translation>
    </message>
    <message>
        <source>Edit synapse %1</source>
        <translation>Synapse %1 bearbeiten</translation>
    </message>
    <message>
        <source>Move neuron %1</source>
        <translation>Neuron %1 verschieben</translation>
    </message>
    <message>
        <source>Move neurons</source>
        <translation>Neuronen verschieben</translation>
    </message>
    <message>
        <source>Facilitate synapse %1 from neuron %2 (making it plastic)</source>
        <translation>Synapse %1 von Neuron %2 aus fazilitieren (sie wird plastisch)</translation>
    </message>
    <message>
        <source>Facilitate synapse %1 from neuron %2</source>
        <translation>Synapse %1 von Neuron %2 aus fazilitieren</translation>
    </message>
</context>
<context>
    <name>arbib::NetworkEditor</name>
    <message>
        <source>Network</source>
        <translation>Netz</translation>
    </message>
    <message>
        <source>Add Neuron</source>
        <translation>Neuron hinzufügen</translation>
    </message>
    <message>
        <source>IR sensory neuron, direct</source>
        <translation>IR-Sinnesneuron, direkt</translation>
    </message>
    <message>
        <source>IR sensory neuron, inverse</source>
        <translation>IR-Sinnesneuron, invers</translation>
    </message>
    <message>
        <source>Light sensory neuron, direct</source>
        <translation>Licht-Sinnesneuron, direkt</translation>
    </message>
    <message>
        <source>Light sensory neuron, inverse</source>
        <translation>Licht-Sinnesneuron, invers</translation>
    </message>
    <message>
        <source>Interneuron</source>
        <translation>Interneuron</translation>
    </message>
    <message>
        <source>Reflex interneuron</source>
        <translation>Reflex-Interneuron</translation>
    </message>
    <message>
        <source>Motor neuron, left forward</source>
        <translation>Motorneuron, links vorwärts</translation>
    </message>
    <message>
        <source>Motor neuron, left reverse</source>
        <translation>Motorneuron, links rückwärts</translation>
    </message>
    <message>
        <source>Motor neuron, right forward</source>
        <translation>Motorneuron, rechts vorwärts</translation>
    </message>
    <message>
        <source>Motor neuron, right reverse</source>
        <translation>Motorneuron, rechts rückwärts</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Auto Layout</source>
        <translation>Auto-Anordnung</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Einpassen</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Exportieren…</translation>
    </message>
    <message>
        <source>Save the diagram as a PNG or SVG picture</source>
        <translation>Das Diagramm als PNG- oder SVG-Bild speichern</translation>
    </message>
    <message>
        <source>&amp;New Network</source>
        <translation>&amp;Neues Netz</translation>
    </message>
    <message>
        <source>&amp;Save Network</source>
        <translation>Netz &amp;speichern</translation>
    </message>
    <message>
        <source>Save Network &amp;As…</source>
        <translation>Netz speichern &amp;unter…</translation>
    </message>
    <message>
        <source>Cannot save the network</source>
        <translation>Netz kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Save Network</source>
        <translation>Netz speichern</translation>
    </message>
    <message>
        <source>ARBIB networks (*.json)</source>
        <translation>ARBIB-Netze (*.json)</translation>
    </message>
    <message>
        <source>Export Diagram</source>
        <translation>Diagramm exportieren</translation>
    </message>
    <message>
        <source>SVG pictures (*.svg);;PNG pictures (*.png)</source>
        <translation>SVG-Bilder (*.svg);;PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <source>Cannot export the diagram</source>
        <translation>Diagramm kann nicht exportiert werden</translation>
    </message>
    <message>
        <source>Bump sensory neuron (contact)</source>
        <translation>Stoß-Sensorneuron (Kontakt)</translation>
    </message>
    <message>
        <source>Drag from one neuron to another to add a synapse, or from a neuron onto a synapse to add a facilitatory synapse (or hold Shift while dragging)</source>
        <translation>Von einem Neuron zu einem anderen ziehen, um eine Synapse hinzuzufügen, oder von einem Neuron auf eine Synapse, um eine fazilitierende Synapse hinzuzufügen (oder beim Ziehen Umschalt halten)</translation>
    </message>
    <message>
        <source>Load into Editor</source>
        <translation>In den Editor laden</translation>
    </message>
    <message>
        <source>Replace the edited network with the network shown</source>
        <translation>Das bearbeitete Netz durch das gezeigte Netz ersetzen</translation>
    </message>
    <message>
        <source>Show Edited Network</source>
        <translation>Bearbeitetes Netz zeigen</translation>
    </message>
    <message>
        <source>Showing %1: read-only.</source>
        <translation>Angezeigt: %1, schreibgeschützt.</translation>
    </message>
    <message>
        <source>The diagram shows the network driving the robot, which is read-only: show the edited network to edit it.</source>
        <translation>Das Diagramm zeigt das Netz, das den Roboter fährt; es ist schreibgeschützt: Zeigen Sie das bearbeitete Netz, um es zu bearbeiten.</translation>
    </message>
    <message>
        <source>Sensors on top, interneurons in layers by their path from the sensors, motors below</source>
        <translation>Sensoren oben, Interneuronen in Schichten nach ihrem Weg von den Sensoren, Motoren unten</translation>
    </message>
    <message>
        <source>Zoom In</source>
        <translation>Vergrößern</translation>
    </message>
    <message>
        <source>Zoom in (or Ctrl+wheel over the diagram)</source>
        <translation>Vergrößern (oder Strg+Mausrad über dem Diagramm)</translation>
    </message>
    <message>
        <source>Zoom Out</source>
        <translation>Verkleinern</translation>
    </message>
    <message>
        <source>Zoom out (or Ctrl+wheel over the diagram)</source>
        <translation>Verkleinern (oder Strg+Mausrad über dem Diagramm)</translation>
    </message>
    <message>
        <source>Show the whole network (Ctrl+wheel over the diagram zooms)</source>
        <translation>Das ganze Netz zeigen (Strg+Mausrad über dem Diagramm zoomt)</translation>
    </message>
</context>
<context>
    <name>arbib::NetworkJson</name>
    <message>
        <source>unknown value &quot;%1&quot;, expected one of: %2</source>
        <translation>unbekannter Wert &quot;%1&quot;, erwartet wird einer von: %2</translation>
    </message>
    <message>
        <source>unknown key</source>
        <translation>unbekannter Schlüssel</translation>
    </message>
    <message>
        <source>must be above 0 ms</source>
        <translation>muss größer als 0 ms sein</translation>
    </message>
    <message>
        <source>threshold %1 mV must be above the reset potential %2 mV</source>
        <translation>die Schwelle %1 mV muss über dem Rücksetzpotential %2 mV liegen</translation>
    </message>
    <message>
        <source>only sensory neurons have a sensor</source>
        <translation>nur Sinnesneuronen haben einen Sensor</translation>
    </message>
    <message>
        <source>only motor neurons have a motor role</source>
        <translation>nur Motorneuronen haben eine Motorrolle</translation>
    </message>
    <message>
        <source>lower bound %1 mV is above the baseline weight_mv %2 mV</source>
        <translation>die Untergrenze %1 mV liegt über dem Grundwert weight_mv %2 mV</translation>
    </message>
    <message>
        <source>upper bound %1 mV is below the baseline weight_mv %2 mV</source>
        <translation>die Obergrenze %1 mV liegt unter dem Grundwert weight_mv %2 mV</translation>
    </message>
    <message>
        <source>synapse %1 is itself facilitatory; facilitation of a facilitatory synapse is not supported</source>
        <translation>Synapse %1 ist selbst fazilitierend; die Fazilitation einer fazilitierenden Synapse wird nicht unterstützt</translation>
    </message>
    <message>
        <source>synapse %1 is not plastic (give it a &quot;plastic&quot; object)</source>
        <translation>Synapse %1 ist nicht plastisch (geben Sie ihr ein &quot;plastic&quot;-Objekt)</translation>
    </message>
    <message>
        <source>a facilitatory weight must be &gt;= 0 mV, found %1</source>
        <translation>ein fazilitierendes Gewicht muss &gt;= 0 mV sein, gefunden %1</translation>
    </message>
    <message>
        <source>duplicate neuron id %1</source>
        <translation>doppelte Neuron-ID %1</translation>
    </message>
    <message>
        <source>plastic synapses need &quot;version&quot;: 2</source>
        <translation>plastische Synapsen erfordern &quot;version&quot;: 2</translation>
    </message>
    <message>
        <source>duplicate synapse id %1</source>
        <translation>doppelte Synapsen-ID %1</translation>
    </message>
    <message>
        <source>presynaptic neuron %1 does not exist</source>
        <translation>das präsynaptische Neuron %1 existiert nicht</translation>
    </message>
    <message>
        <source>needs exactly one of &quot;post&quot; (a neuron) and &quot;post_synapse&quot; (a synapse)</source>
        <translation>benötigt genau eines von &quot;post&quot; (ein Neuron) und &quot;post_synapse&quot; (eine Synapse)</translation>
    </message>
    <message>
        <source>postsynaptic neuron %1 does not exist</source>
        <translation>das postsynaptische Neuron %1 existiert nicht</translation>
    </message>
    <message>
        <source>synapse %1 is not listed before this one</source>
        <translation>Synapse %1 steht nicht vor dieser</translation>
    </message>
    <message>
        <source>a facilitatory synapse (post_synapse) cannot be plastic</source>
        <translation>eine fazilitierende Synapse (post_synapse) kann nicht plastisch sein</translation>
    </message>
    <message>
        <source>not saved, the network is invalid: %1</source>
        <translation>nicht gespeichert, das Netz ist ungültig: %1</translation>
    </message>
</context>
<context>
    <name>arbib::NeuronItem</name>
    <message>
        <source>Neuron %1 (%2)</source>
        <translation>Neuron %1 (%2)</translation>
    </message>
    <message>
        <source>, %1 sensor %2, %3 mode</source>
        <translation>, Sensor %1 %2, Modus %3</translation>
    </message>
    <message>
        <source>direct</source>
        <translation>direkt</translation>
    </message>
    <message>
        <source>inverse</source>
        <translation>invers</translation>
    </message>
</context>
<context>
    <name>arbib::OdometryOverlay</name>
    <message>
        <source>real robot, estimated (odometry)</source>
        <translation>echter Roboter, geschätzt (Odometrie)</translation>
    </message>
</context>
<context>
    <name>arbib::PlacementView</name>
    <message>
        <source>wall</source>
        <translation>Wand</translation>
    </message>
    <message>
        <source>open space: nothing within 20 cm, no lamp near</source>
        <translation>freier Raum: nichts im Umkreis von 20 cm, keine Lampe in der Nähe</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
</context>
<context>
    <name>arbib::PropertyPanel</name>
    <message>
        <source>Sensory</source>
        <translation>Sinnesneuron</translation>
    </message>
    <message>
        <source>Interneuron</source>
        <translation>Interneuron</translation>
    </message>
    <message>
        <source>Reflex interneuron</source>
        <translation>Reflex-Interneuron</translation>
    </message>
    <message>
        <source>Motor</source>
        <translation>Motor</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>IR proximity</source>
        <translation>IR-Nähe</translation>
    </message>
    <message>
        <source>Ambient light</source>
        <translation>Umgebungslicht</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <source>Direct</source>
        <translation>Direkt</translation>
    </message>
    <message>
        <source>Inverse</source>
        <translation>Invers</translation>
    </message>
    <message>
        <source>Direct: fires in proportion to the stimulus; inverse: to its absence</source>
        <translation>Direkt: feuert proportional zum Reiz; invers: zu seinem Fehlen</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Modus</translation>
    </message>
    <message>
        <source> mV</source>
        <translation> mV</translation>
    </message>
    <message>
        <source>Depolarisation at full stimulus (V∞ − E_L)</source>
        <translation>Depolarisation bei vollem Reiz (V∞ − E_L)</translation>
    </message>
    <message>
        <source>Sensor gain</source>
        <translation>Sensorverstärkung</translation>
    </message>
    <message>
        <source>Left forward</source>
        <translation>Links vorwärts</translation>
    </message>
    <message>
        <source>Left reverse</source>
        <translation>Links rückwärts</translation>
    </message>
    <message>
        <source>Right forward</source>
        <translation>Rechts vorwärts</translation>
    </message>
    <message>
        <source>Right reverse</source>
        <translation>Rechts rückwärts</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>Resting E_L</source>
        <translation>Ruhepotential E_L</translation>
    </message>
    <message>
        <source>Threshold V_th</source>
        <translation>Schwelle V_th</translation>
    </message>
    <message>
        <source>Reset V_reset</source>
        <translation>Rücksetzwert V_reset</translation>
    </message>
    <message>
        <source>Time constant τ_m</source>
        <translation>Zeitkonstante τ_m</translation>
    </message>
    <message>
        <source>Refractory t_ref</source>
        <translation>Refraktärzeit t_ref</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>Beschriftung</translation>
    </message>
    <message>
        <source>Positive: excitatory; negative: inhibitory</source>
        <translation>Positiv: erregend; negativ: hemmend</translation>
    </message>
    <message>
        <source> step(s)</source>
        <translation> Schritt(e)</translation>
    </message>
    <message>
        <source>Weight</source>
        <translation>Gewicht</translation>
    </message>
    <message>
        <source>Delay</source>
        <translation>Verzögerung</translation>
    </message>
    <message>
        <source>Neuron %1</source>
        <translation>Neuron %1</translation>
    </message>
    <message>
        <source>Synapse %1: neuron %2 → neuron %3</source>
        <translation>Synapse %1: Neuron %2 → Neuron %3</translation>
    </message>
    <message>
        <source>Select a neuron or a synapse to edit it.

Drag a neuron to move it; Shift+drag from one neuron to another (or use Connect) to add a synapse, from a neuron onto a synapse to add a facilitatory synapse.</source>
        <translation>Ein Neuron oder eine Synapse auswählen, um es zu bearbeiten.

Ein Neuron ziehen, um es zu verschieben; Umschalt+Ziehen von einem Neuron zu einem anderen (oder „Verbinden“) fügt eine Synapse hinzu, von einem Neuron auf eine Synapse eine fazilitierende Synapse.</translation>
    </message>
    <message>
        <source>Bump (contact)</source>
        <translation>Stoß (Kontakt)</translation>
    </message>
    <message>
        <source>Plastic (learns)</source>
        <translation>Plastisch (lernt)</translation>
    </message>
    <message>
        <source>Habituates with use, is raised by facilitatory synapses (sensitisation) and more so when paired with its own activity (conditioning); the weight is then its baseline</source>
        <translation>Gewöhnt sich bei Gebrauch, wird von fazilitierenden Synapsen verstärkt (Sensitivierung), stärker noch, wenn diese auf ihre eigene Aktivität folgen (Konditionierung); das Gewicht ist dann ihr Grundwert</translation>
    </message>
    <message>
        <source>Habituation k_h</source>
        <translation>Habituation k_h</translation>
    </message>
    <message>
        <source>Recovery τ_r</source>
        <translation>Erholung τ_r</translation>
    </message>
    <message>
        <source>Pairing window</source>
        <translation>Paarungsfenster</translation>
    </message>
    <message>
        <source>Associative gain k_a</source>
        <translation>Assoziative Verstärkung k_a</translation>
    </message>
    <message>
        <source>Associative τ_a</source>
        <translation>Assoziatives τ_a</translation>
    </message>
    <message>
        <source>Efficacy min</source>
        <translation>Wirksamkeit min</translation>
    </message>
    <message>
        <source>Efficacy max</source>
        <translation>Wirksamkeit max</translation>
    </message>
    <message>
        <source>Fraction of (efficacy − min) that each transmitted spike removes (habituation)</source>
        <translation>Anteil von (Wirksamkeit − min), den jeder übertragene Spike abzieht (Habituation)</translation>
    </message>
    <message>
        <source>Time constant of the short-term efficacy back to the baseline</source>
        <translation>Zeitkonstante der Kurzzeit-Wirksamkeit zurück zum Grundwert</translation>
    </message>
    <message>
        <source>A facilitatory spike is paired when this synapse&apos;s presynaptic neuron fired at most this long before</source>
        <translation>Ein fazilitierender Spike ist gepaart, wenn das präsynaptische Neuron dieser Synapse höchstens so lange vorher gefeuert hat</translation>
    </message>
    <message>
        <source>A paired facilitatory spike adds this times its facilitation to the associative part</source>
        <translation>Ein gepaarter fazilitierender Spike addiert dieses Vielfache seiner Fazilitierung zum assoziativen Anteil</translation>
    </message>
    <message>
        <source>Time constant of the associative (conditioned) part back to 0</source>
        <translation>Zeitkonstante des assoziativen (konditionierten) Anteils zurück auf 0</translation>
    </message>
    <message>
        <source>Lower efficacy bound (at most the baseline)</source>
        <translation>Untere Grenze der Wirksamkeit (höchstens der Grundwert)</translation>
    </message>
    <message>
        <source>Upper efficacy bound (at least the baseline)</source>
        <translation>Obere Grenze der Wirksamkeit (mindestens der Grundwert)</translation>
    </message>
    <message>
        <source>Facilitatory synapse %1: neuron %2 → synapse %3</source>
        <translation>Fazilitierende Synapse %1: Neuron %2 → Synapse %3</translation>
    </message>
    <message>
        <source>Facilitation</source>
        <translation>Fazilitierung</translation>
    </message>
    <message>
        <source>Added to the target&apos;s efficacy by each spike</source>
        <translation>Wird bei jedem Spike zur Wirksamkeit des Ziels addiert</translation>
    </message>
    <message>
        <source>Baseline w0</source>
        <translation>Grundwert w0</translation>
    </message>
    <message>
        <source>Facilitated by synapse(s) %1</source>
        <translation>Fazilitiert von Synapse(n) %1</translation>
    </message>
    <message>
        <source>Synapse %1 stays plastic: facilitatory synapse(s) %2 act on it. Delete them first.</source>
        <translation>Synapse %1 bleibt plastisch: die fazilitierende(n) Synapse(n) %2 wirken auf sie. Zuerst diese löschen.</translation>
    </message>
    <message>
        <source>Edit refused: %1</source>
        <translation>Änderung abgelehnt: %1</translation>
    </message>
</context>
<context>
    <name>arbib::Protocol</name>
    <message>
        <source>no error</source>
        <translation>kein Fehler</translation>
    </message>
    <message>
        <source>garbage</source>
        <translation>unlesbare Daten</translation>
    </message>
    <message>
        <source>wrong reply</source>
        <translation>falsche Antwort</translation>
    </message>
    <message>
        <source>wrong number of values</source>
        <translation>falsche Anzahl von Werten</translation>
    </message>
    <message>
        <source>value out of range</source>
        <translation>Wert außerhalb des Bereichs</translation>
    </message>
    <message>
        <source>%1 to %2: %3 (got %4)</source>
        <translation>%1 auf %2: %3 (erhalten: %4)</translation>
    </message>
    <message>
        <source>empty line</source>
        <translation>leere Zeile</translation>
    </message>
    <message>
        <source>control bytes in the reply</source>
        <translation>Steuerbytes in der Antwort</translation>
    </message>
    <message>
        <source>a reply starts with a letter</source>
        <translation>eine Antwort beginnt mit einem Buchstaben</translation>
    </message>
    <message>
        <source>expected &apos;,&apos; after the letter</source>
        <translation>&apos;,&apos; nach dem Buchstaben erwartet</translation>
    </message>
    <message>
        <source>expected a reply starting &apos;%1&apos;</source>
        <translation>erwartet wird eine Antwort, die mit &apos;%1&apos; beginnt</translation>
    </message>
    <message>
        <source>expected %1 value(s)</source>
        <translation>%1 Wert(e) erwartet</translation>
    </message>
    <message>
        <source>empty version field</source>
        <translation>leeres Versionsfeld</translation>
    </message>
    <message>
        <source>value %1 is not an integer</source>
        <translation>Wert %1 ist keine ganze Zahl</translation>
    </message>
    <message>
        <source>value %1 = %2 outside %3..%4</source>
        <translation>Wert %1 = %2 außerhalb von %3..%4</translation>
    </message>
</context>
<context>
    <name>arbib::Reproduction</name>
    <message>
        <source>already exists and is not empty; use --resume to continue the experiment in it or --force to replace it</source>
        <translation>existiert bereits und ist nicht leer; mit --resume wird das Experiment darin fortgesetzt, mit --force ersetzt</translation>
    </message>
    <message>
        <source>cannot remove the earlier results</source>
        <translation>die früheren Ergebnisse können nicht entfernt werden</translation>
    </message>
    <message>
        <source>line %1: expected a header with generation, best and mean</source>
        <translation>Zeile %1: erwartet wird eine Kopfzeile mit generation, best und mean</translation>
    </message>
    <message>
        <source>line %1: expected numbers in the generation, best and mean columns</source>
        <translation>Zeile %1: erwartet werden Zahlen in den Spalten generation, best und mean</translation>
    </message>
    <message>
        <source>cannot create the directory</source>
        <translation>das Verzeichnis kann nicht angelegt werden</translation>
    </message>
    <message>
        <source>test steps</source>
        <translation>Testschritte</translation>
    </message>
    <message>
        <source>must be at least 1</source>
        <translation>muss mindestens 1 sein</translation>
    </message>
    <message>
        <source>already exists and is not empty; use --resume to continue the reproduction in it or --force to replace it</source>
        <translation>existiert bereits und ist nicht leer; mit --resume wird die Reproduktion darin fortgesetzt, mit --force ersetzt</translation>
    </message>
    <message>
        <source>run %1 has finished %2 of %3 generations; run it (arbib reproduce --run %1 --resume) before collecting</source>
        <translation>Lauf %1 hat %2 von %3 Generationen beendet; führen Sie ihn aus (arbib reproduce --run %1 --resume), bevor Sie sammeln</translation>
    </message>
    <message>
        <source>the run was tested for %1 steps; collect with --test-steps %1 (or run the tasks again)</source>
        <translation>der Lauf wurde über %1 Schritte getestet; sammeln Sie mit --test-steps %1 (oder führen Sie die Aufgaben erneut aus)</translation>
    </message>
</context>
<context>
    <name>arbib::RobotLink</name>
    <message>
        <source>no error</source>
        <translation>kein Fehler</translation>
    </message>
    <message>
        <source>cannot open</source>
        <translation>Öffnen nicht möglich</translation>
    </message>
    <message>
        <source>no reply</source>
        <translation>keine Antwort</translation>
    </message>
    <message>
        <source>garbage</source>
        <translation>unlesbare Daten</translation>
    </message>
    <message>
        <source>wrong reply</source>
        <translation>falsche Antwort</translation>
    </message>
    <message>
        <source>device lost</source>
        <translation>Gerät verloren</translation>
    </message>
    <message>
        <source>busy</source>
        <translation>belegt</translation>
    </message>
    <message>
        <source>not open</source>
        <translation>nicht geöffnet</translation>
    </message>
</context>
<context>
    <name>arbib::RobotMapping</name>
    <message>
        <source>expected 8 curves, one per sensor</source>
        <translation>erwartet werden 8 Kurven, eine je Sensor</translation>
    </message>
    <message>
        <source>expected an array of [raw, model] points</source>
        <translation>erwartet wird ein Array von Punkten [raw, model]</translation>
    </message>
    <message>
        <source>expected [raw, model]</source>
        <translation>[raw, model] erwartet</translation>
    </message>
</context>
<context>
    <name>arbib::RobotPanel</name>
    <message>
        <source>left 90°</source>
        <translation>links 90°</translation>
    </message>
    <message>
        <source>left 45°</source>
        <translation>links 45°</translation>
    </message>
    <message>
        <source>left 10°</source>
        <translation>links 10°</translation>
    </message>
    <message>
        <source>right 10°</source>
        <translation>rechts 10°</translation>
    </message>
    <message>
        <source>right 45°</source>
        <translation>rechts 45°</translation>
    </message>
    <message>
        <source>right 90°</source>
        <translation>rechts 90°</translation>
    </message>
    <message>
        <source>back right</source>
        <translation>hinten rechts</translation>
    </message>
    <message>
        <source>back left</source>
        <translation>hinten links</translation>
    </message>
    <message>
        <source>IR proximity</source>
        <translation>IR-Nähe</translation>
    </message>
    <message>
        <source>Raw IR value, 0 (nothing) to 1023 (touching)</source>
        <translation>IR-Rohwert, 0 (nichts) bis 1023 (Berührung)</translation>
    </message>
    <message>
        <source>Ambient light</source>
        <translation>Umgebungslicht</translation>
    </message>
    <message>
        <source>Raw light value, ~50 (bright) to ~500 (dark); the bar shows brightness</source>
        <translation>Licht-Rohwert, ~50 (hell) bis ~500 (dunkel); der Balken zeigt die Helligkeit</translation>
    </message>
    <message>
        <source>Wheel speeds (mm/s)</source>
        <translation>Radgeschwindigkeiten (mm/s)</translation>
    </message>
    <message>
        <source>left</source>
        <translation>links</translation>
    </message>
    <message>
        <source>right</source>
        <translation>rechts</translation>
    </message>
    <message>
        <source>x %1 mm, y %2 mm, heading %3°</source>
        <translation>x %1 mm, y %2 mm, Richtung %3°</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>Simulated</source>
        <translation>Simuliert</translation>
    </message>
    <message>
        <source>The simulated Khepera in the arena drives the plots and values</source>
        <translation>Der simulierte Khepera in der Arena liefert die Diagramme und Werte</translation>
    </message>
    <message>
        <source>The network drives a real Khepera over its serial link</source>
        <translation>Das Netz steuert einen echten Khepera über seine serielle Verbindung</translation>
    </message>
    <message>
        <source>Connection…</source>
        <translation>Verbindung…</translation>
    </message>
    <message>
        <source>Serial port and baud rate of the real Khepera</source>
        <translation>Serielle Schnittstelle und Baudrate des echten Khepera</translation>
    </message>
    <message>
        <source>The speed command last sent to the real robot, in D units of 8 mm/s</source>
        <translation>Der zuletzt an den echten Roboter gesendete Geschwindigkeitsbefehl, in D-Einheiten zu 8 mm/s</translation>
    </message>
    <message>
        <source>no device chosen</source>
        <translation>kein Gerät gewählt</translation>
    </message>
    <message>
        <source>Connected: %1</source>
        <translation>Verbunden: %1</translation>
    </message>
    <message>
        <source>Connected: %1 (%2)</source>
        <translation>Verbunden: %1 (%2)</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Verbinde mit %1…</translation>
    </message>
    <message>
        <source>Disconnected (%1)</source>
        <translation>Getrennt (%1)</translation>
    </message>
    <message>
        <source>Loop: not running</source>
        <translation>Regelschleife: läuft nicht</translation>
    </message>
    <message>
        <source>Loop: paused (press Start to drive)</source>
        <translation>Regelschleife: pausiert (Start drücken zum Fahren)</translation>
    </message>
    <message>
        <source>Loop: running, measuring the rate…</source>
        <translation>Regelschleife: läuft, Rate wird gemessen…</translation>
    </message>
    <message>
        <source>Loop: %1 Hz</source>
        <translation>Regelschleife: %1 Hz</translation>
    </message>
    <message>
        <source>Last error: %1</source>
        <translation>Letzter Fehler: %1</translation>
    </message>
    <message>
        <source>Command: D,%1,%2</source>
        <translation>Befehl: D,%1,%2</translation>
    </message>
    <message>
        <source>Estimated (odometry): x %1 mm, y %2 mm, heading %3°</source>
        <translation>Geschätzt (Odometrie): x %1 mm, y %2 mm, Richtung %3°</translation>
    </message>
    <message>
        <source>The simulated robot hit an obstacle in the last step (the contact model&apos;s bump state, as Michel&apos;s simulator shows it)</source>
        <translation>Der simulierte Roboter ist im letzten Schritt an ein Hindernis gestoßen (der Stoßzustand des Kontaktmodells, wie ihn Michels Simulator zeigt)</translation>
    </message>
    <message>
        <source>(Bump)</source>
        <translation>(Stoß)</translation>
    </message>
    <message>
        <source>No contact</source>
        <translation>Kein Kontakt</translation>
    </message>
    <message>
        <source>No reading from the robot</source>
        <translation>Keine Messwerte vom Roboter</translation>
    </message>
    <message>
        <source>Commands whose reply did not come even when sent a second time, of all commands sent since connecting; and how many were sent a second time</source>
        <translation>Befehle, deren Antwort auch nach erneutem Senden ausblieb, von allen seit dem Verbinden gesendeten Befehlen; und wie viele ein zweites Mal gesendet wurden</translation>
    </message>
    <message>
        <source>Lost replies: %1 of %2 (%3 resent)</source>
        <translation>Verlorene Antworten: %1 von %2 (%3 erneut gesendet)</translation>
    </message>
    <message>
        <source>The speed command last sent to the real robot, in e-puck steps/s (0.1288 mm a step)</source>
        <translation>Der zuletzt an den echten Roboter gesendete Geschwindigkeitsbefehl, in e-puck-Schritten/s (0,1288 mm je Schritt)</translation>
    </message>
    <message>
        <source>Command: D,%1,%2 steps/s</source>
        <translation>Befehl: D,%1,%2 Schritte/s</translation>
    </message>
    <message>
        <source>Real robot</source>
        <translation>Echter Roboter</translation>
    </message>
</context>
<context>
    <name>arbib::SerialLink</name>
    <message>
        <source>%1 at %2 baud</source>
        <translation>%1 mit %2 Baud</translation>
    </message>
    <message>
        <source>%1 is already open</source>
        <translation>%1 ist bereits geöffnet</translation>
    </message>
    <message>
        <source>no serial device given</source>
        <translation>kein serielles Gerät angegeben</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>%1 kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>%1 is not connected</source>
        <translation>%1 ist nicht verbunden</translation>
    </message>
    <message>
        <source>a request to %1 is already running</source>
        <translation>eine Anfrage an %1 läuft bereits</translation>
    </message>
    <message>
        <source>more than %1 bytes without a line end</source>
        <translation>mehr als %1 Bytes ohne Zeilenende</translation>
    </message>
    <message>
        <source>garbage from %1 in reply to %2 (%3 attempt(s)): %4; is the baud rate right (%5)?</source>
        <translation>unlesbare Daten von %1 als Antwort auf %2 (%3 Versuch(e)): %4; stimmt die Baudrate (%5)?</translation>
    </message>
    <message>
        <source>wrong reply from %1 to %2 (%3 attempt(s)): %4</source>
        <translation>falsche Antwort von %1 auf %2 (%3 Versuch(e)): %4</translation>
    </message>
    <message>
        <source>BIOS %1, protocol %2</source>
        <translation>BIOS %1, Protokoll %2</translation>
    </message>
    <message>
        <source>%1 went away (%2): unplugged, switched off, or the emulator stopped</source>
        <translation>%1 ist verschwunden (%2): ausgesteckt, ausgeschaltet oder der Emulator wurde beendet</translation>
    </message>
    <message>
        <source>no reply to %1 from %2: %3 command(s) in a row unanswered, each sent twice with %4 ms to answer; is the robot on, connected and set to %5 baud?</source>
        <translation>keine Antwort auf %1 von %2: %3 Befehl(e) hintereinander unbeantwortet, jeder zweimal gesendet mit %4 ms Antwortzeit; ist der Roboter eingeschaltet, verbunden und auf %5 Baud eingestellt?</translation>
    </message>
    <message>
        <source>e-puck on %1 at %2 baud</source>
        <translation>e-puck an %1 mit %2 Baud</translation>
    </message>
    <message>
        <source>%1 baud is not a %2 rate (%3)</source>
        <translation>%1 Baud ist keine Rate des %2 (%3)</translation>
    </message>
    <message>
        <source>cannot configure %1 (%2 baud, 8N%3): %4</source>
        <translation>%1 lässt sich nicht einrichten (%2 Baud, 8N%3): %4</translation>
    </message>
</context>
<context>
    <name>arbib::SimulatedLink</name>
    <message>
        <source>simulated Khepera</source>
        <translation>simulierter Khepera</translation>
    </message>
    <message>
        <source>the simulated link is closed</source>
        <translation>die simulierte Verbindung ist geschlossen</translation>
    </message>
    <message>
        <source>a request is already running</source>
        <translation>eine Anfrage läuft bereits</translation>
    </message>
</context>
<context>
    <name>arbib::Stimulus</name>
    <message>
        <source>line %1: header lacks column &apos;%2&apos; (a stimulus needs ir0..ir7 and light0..light7)</source>
        <translation>Zeile %1: der Kopfzeile fehlt die Spalte &apos;%2&apos; (ein Stimulus braucht ir0..ir7 und light0..light7)</translation>
    </message>
    <message>
        <source>line %1: %2 cells, column &apos;%3&apos; missing</source>
        <translation>Zeile %1: %2 Zellen, Spalte &apos;%3&apos; fehlt</translation>
    </message>
    <message>
        <source>line %1: column &apos;%2&apos; is not a finite number</source>
        <translation>Zeile %1: Spalte &apos;%2&apos; ist keine endliche Zahl</translation>
    </message>
    <message>
        <source>no header line: not a trace or stimulus file</source>
        <translation>keine Kopfzeile: keine Trace- oder Stimulusdatei</translation>
    </message>
    <message>
        <source>the stimulus has no rows</source>
        <translation>der Stimulus hat keine Zeilen</translation>
    </message>
</context>
<context>
    <name>arbib::SynapseItem</name>
    <message>
        <source>Synapse %1: %2 → %3, %4 mV, delay %5 step(s)</source>
        <translation>Synapse %1: %2 → %3, %4 mV, Verzögerung %5 Schritt(e)</translation>
    </message>
    <message>
        <source>Plastic: efficacy within [%1, %2] mV, baseline %3 mV</source>
        <translation>Plastisch: Wirksamkeit in [%1, %2] mV, Grundwert %3 mV</translation>
    </message>
    <message>
        <source>Facilitatory synapse %1: neuron %2 → synapse %3, +%4 mV per spike, delay %5 step(s)</source>
        <translation>Fazilitierende Synapse %1: Neuron %2 → Synapse %3, +%4 mV pro Spike, Verzögerung %5 Schritt(e)</translation>
    </message>
</context>
<context>
    <name>arbib::TraceIO</name>
    <message>
        <source>line %1: header lacks column &apos;%2&apos;</source>
        <translation>Zeile %1: der Kopfzeile fehlt die Spalte &apos;%2&apos;</translation>
    </message>
    <message>
        <source>line %1: %2 cells, expected at least %3</source>
        <translation>Zeile %1: %2 Zellen, erwartet mindestens %3</translation>
    </message>
    <message>
        <source>line %1: column &apos;%2&apos; is not a finite number</source>
        <translation>Zeile %1: Spalte &apos;%2&apos; ist keine endliche Zahl</translation>
    </message>
    <message>
        <source>no header line: not a trace file</source>
        <translation>keine Kopfzeile: keine Trace-Datei</translation>
    </message>
    <message>
        <source>the trace has no rows</source>
        <translation>die Trace hat keine Zeilen</translation>
    </message>
</context>
<context>
    <name>arbib::World</name>
    <message>
        <source>arena size must be positive and finite</source>
        <translation>die Arenagröße muss positiv und endlich sein</translation>
    </message>
    <message>
        <source>robot start pose is not finite</source>
        <translation>die Startpose des Roboters ist nicht endlich</translation>
    </message>
    <message>
        <source>robot start pose is outside the arena</source>
        <translation>die Startpose des Roboters liegt außerhalb der Arena</translation>
    </message>
    <message>
        <source>object %1 (id %2): id must be positive</source>
        <translation>Objekt %1 (ID %2): die ID muss positiv sein</translation>
    </message>
    <message>
        <source>object %1 (id %2): duplicate id</source>
        <translation>Objekt %1 (ID %2): doppelte ID</translation>
    </message>
    <message>
        <source>object %1 (id %2): a coordinate or size is not finite</source>
        <translation>Objekt %1 (ID %2): eine Koordinate oder Größe ist nicht endlich</translation>
    </message>
    <message>
        <source>object %1 (id %2): length and width must be positive</source>
        <translation>Objekt %1 (ID %2): Länge und Breite müssen positiv sein</translation>
    </message>
    <message>
        <source>object %1 (id %2): extends outside the %3 m x %4 m arena</source>
        <translation>Objekt %1 (ID %2): ragt aus der Arena von %3 m x %4 m heraus</translation>
    </message>
</context>
<context>
    <name>arbib::WorldCommands</name>
    <message>
        <source>Add %1</source>
        <translation>%1 hinzufügen</translation>
    </message>
    <message>
        <source>Delete object %1</source>
        <translation>Objekt %1 löschen</translation>
    </message>
    <message>
        <source>Change %1</source>
        <translation>%1 ändern</translation>
    </message>
    <message>
        <source>Move the robot</source>
        <translation>Roboter verschieben</translation>
    </message>
</context>
<context>
    <name>arbib::WorldEditor</name>
    <message>
        <source>&amp;Edit World</source>
        <translation>Welt &amp;bearbeiten</translation>
    </message>
    <message>
        <source>Edit the world with the mouse: add, move, rotate and delete objects, drag the robot (right button pans)</source>
        <translation>Die Welt mit der Maus bearbeiten: Objekte hinzufügen, verschieben, drehen und löschen, den Roboter ziehen (rechte Taste verschiebt die Ansicht)</translation>
    </message>
    <message>
        <source>Select</source>
        <translation>Auswählen</translation>
    </message>
    <message>
        <source>Wall</source>
        <translation>Wand</translation>
    </message>
    <message>
        <source>Brick</source>
        <translation>Ziegel</translation>
    </message>
    <message>
        <source>Lamp</source>
        <translation>Lampe</translation>
    </message>
    <message>
        <source>Cork</source>
        <translation>Korken</translation>
    </message>
    <message>
        <source>Turn Left 15°</source>
        <translation>15° nach links drehen</translation>
    </message>
    <message>
        <source>Turn Right 15°</source>
        <translation>15° nach rechts drehen</translation>
    </message>
    <message>
        <source>Delete Object</source>
        <translation>Objekt löschen</translation>
    </message>
    <message>
        <source>Lamp On/Off</source>
        <translation>Lampe an/aus</translation>
    </message>
</context>
<context>
    <name>arbib::WorldJson</name>
    <message>
        <source>unknown key</source>
        <translation>unbekannter Schlüssel</translation>
    </message>
    <message>
        <source>give either %1 or %2, not both</source>
        <translation>geben Sie entweder %1 oder %2 an, nicht beide</translation>
    </message>
    <message>
        <source>must be positive</source>
        <translation>muss positiv sein</translation>
    </message>
    <message>
        <source>duplicate id %1</source>
        <translation>doppelte ID %1</translation>
    </message>
    <message>
        <source>unknown kind &quot;%1&quot; (expected wall, brick, lamp, cork or rect)</source>
        <translation>unbekannte Art &quot;%1&quot; (erwartet: wall, brick, lamp, cork oder rect)</translation>
    </message>
    <message>
        <source>only lamps have lamp_on</source>
        <translation>nur Lampen haben lamp_on</translation>
    </message>
    <message>
        <source>the object extends outside the %1 m x %2 m arena</source>
        <translation>das Objekt ragt aus der Arena von %1 m x %2 m heraus</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>The example network %1 is missing from this build.</source>
        <translation>Das Beispielnetz %1 fehlt in diesem Build.</translation>
    </message>
    <message>
        <source>Watch a spiking nervous system drive a simulated Khepera robot.</source>
        <translation>Zusehen, wie ein spikendes Nervensystem einen simulierten Khepera-Roboter steuert.</translation>
    </message>
    <message>
        <source>Network file to run instead of the Figure 2 example.</source>
        <translation>Netzdatei, die statt des Beispiels aus Abbildung 2 läuft.</translation>
    </message>
    <message>
        <source>FILE</source>
        <translation>DATEI</translation>
    </message>
    <message>
        <source>Built-in world name or world file (.json or .world).</source>
        <translation>Name einer eingebauten Welt oder Weltdatei (.json oder .world).</translation>
    </message>
    <message>
        <source>NAME|FILE</source>
        <translation>NAME|DATEI</translation>
    </message>
    <message>
        <source>Open paused instead of running.</source>
        <translation>Angehalten statt laufend öffnen.</translation>
    </message>
    <message>
        <source>User interface language (en, fr, de).</source>
        <translation>Sprache der Oberfläche (en, fr, de).</translation>
    </message>
    <message>
        <source>CODE</source>
        <translation>CODE</translation>
    </message>
    <message>
        <source>Start an evolution job with this configuration file.</source>
        <translation>Einen Evolutionslauf mit dieser Konfigurationsdatei starten.</translation>
    </message>
    <message>
        <source>CONFIG</source>
        <translation>KONFIG</translation>
    </message>
    <message>
        <source>Output directory of the --evolve job (replaced).</source>
        <translation>Ausgabeverzeichnis des --evolve-Laufs (wird ersetzt).</translation>
    </message>
    <message>
        <source>DIR</source>
        <translation>VERZ</translation>
    </message>
    <message>
        <source>Evaluation threads of the --evolve job (0 = all).</source>
        <translation>Auswertungs-Threads des --evolve-Laufs (0 = alle).</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>With --evolve: print generations per second and the event loop&apos;s worst delay, then quit.</source>
        <translation>Mit --evolve: Generationen je Sekunde und die größte Verzögerung der Ereignisschleife ausgeben, dann beenden.</translation>
    </message>
    <message>
        <source>No example network</source>
        <translation>Kein Beispielnetz</translation>
    </message>
    <message>
        <source>serial:DEVICE</source>
        <translation>serial:GERÄT</translation>
    </message>
    <message>
        <source>B</source>
        <translation>B</translation>
    </message>
    <message>
        <source>Follow the evolution job in this directory read-only (a cluster job&apos;s shared directory): its charts grow as its files do.</source>
        <translation>Den Evolutionsauftrag in diesem Verzeichnis nur lesend verfolgen (das gemeinsame Verzeichnis eines Cluster-Auftrags): seine Diagramme wachsen mit seinen Dateien.</translation>
    </message>
    <message>
        <source>arbib-workbench: --watch-job and --evolve exclude each other</source>
        <translation>arbib-workbench: --watch-job und --evolve schließen einander aus</translation>
    </message>
    <message>
        <source>%1: --watch-job: not an existing directory</source>
        <translation>%1: --watch-job: kein vorhandenes Verzeichnis</translation>
    </message>
    <message>
        <source>Drive a real robot on this serial device: a Khepera (serial:/dev/ttyUSB0, serial:/tmp/khepera) or an e-puck (epuck-serial:/dev/rfcomm0).</source>
        <translation>Einen echten Roboter an diesem seriellen Gerät steuern: einen Khepera (serial:/dev/ttyUSB0, serial:/tmp/khepera) oder einen e-puck (epuck-serial:/dev/rfcomm0).</translation>
    </message>
    <message>
        <source>Baud rate of --robot (Khepera: 9600, 19200, 38400, 57600, 115200, default 38400; e-puck: default 115200).</source>
        <translation>Baudrate von --robot (Khepera: 9600, 19200, 38400, 57600, 115200, Vorgabe 38400; e-puck: Vorgabe 115200).</translation>
    </message>
</context>
</TS>
