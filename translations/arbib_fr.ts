<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR">
<context>
    <name>arbib::ArenaView</name>
    <message>
        <source>Wheel: zoom. Drag: pan. Double-click: fit to window.</source>
        <translation>Molette : zoom. Glisser : défiler. Double-clic : ajuster à la fenêtre.</translation>
    </message>
</context>
<context>
    <name>arbib::BuiltinWorlds</name>
    <message>
        <source>no built-in world of this name (known: %1)</source>
        <translation>aucun monde intégré de ce nom (mondes connus : %1)</translation>
    </message>
    <message>
        <source>not a built-in world (%1) and not a .json or .world file</source>
        <translation>ni un monde intégré (%1), ni un fichier .json ou .world</translation>
    </message>
</context>
<context>
    <name>arbib::CalibrationFit</name>
    <message>
        <source>no open-space readings: the offsets and the light baseline need them</source>
        <translation>aucune lecture en espace libre : les décalages et la ligne de base de lumière en ont besoin</translation>
    </message>
    <message>
        <source>IR sensor %1: only %2 placement(s) without saturation (1023); at least three distances are needed, farther from the wall</source>
        <translation>capteur IR %1 : seulement %2 placement(s) sans saturation (1023) ; au moins trois distances sont nécessaires, plus loin du mur</translation>
    </message>
    <message>
        <source>IR sensor %1: its reading does not grow as the wall comes nearer (fitted gain %2): is the sensor covered, broken, or were the placements wrong?</source>
        <translation>capteur IR %1 : sa lecture ne croît pas quand le mur se rapproche (gain ajusté %2) : le capteur est-il couvert, cassé, ou les placements étaient-ils faux ?</translation>
    </message>
    <message>
        <source>light sensor %1 reads %2 in open space, far brighter than a room without a lamp near (a Khepera reads ~400-500 there): is a lamp on the robot?</source>
        <translation>le capteur de lumière %1 lit %2 en espace libre, bien plus clair qu’une pièce sans lampe proche (un Khepera y lit ~400-500) : une lampe éclaire-t-elle le robot ?</translation>
    </message>
</context>
<context>
    <name>arbib::CalibrationRig</name>
    <message>
        <source>the robot in open space: nothing within 20 cm of it, and no lamp near (this reads the ambient baseline)</source>
        <translation>le robot en espace libre : rien à moins de 20 cm, et aucune lampe proche (on lit ainsi la ligne de base ambiante)</translation>
    </message>
    <message>
        <source>sensor %1 facing the wall squarely, %2 mm from it (the body&apos;s edge about %3 mm)</source>
        <translation>capteur %1 face au mur, d’équerre, à %2 mm (le bord du corps à environ %3 mm)</translation>
    </message>
    <message>
        <source> and </source>
        <translation> et </translation>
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
        <translation>lumière 0 %1</translation>
    </message>
    <message>
        <source>Last placement read: %1 (mean ± sd of %2 reads).</source>
        <translation>Dernier placement lu : %1 (moyenne ± écart-type de %2 lectures).</translation>
    </message>
    <message>
        <source>Place the robot and read its sensors</source>
        <translation>Placez le robot et lisez ses capteurs</translation>
    </message>
    <message>
        <source>A flat, light wall; place the robot as each step shows, then press Read sensors.</source>
        <translation>Un mur plat et clair ; placez le robot comme chaque étape l’indique, puis appuyez sur Lire les capteurs.</translation>
    </message>
    <message>
        <source>The fitted calibration</source>
        <translation>L’étalonnage ajusté</translation>
    </message>
    <message>
        <source>Each IR sensor&apos;s readings (points: means over the reads; hollow: saturated, left out) against its fitted curve gain × Khepera II curve + offset. Finish saves the calibration and the connection uses it.</source>
        <translation>Les lectures de chaque capteur IR (points : moyennes des lectures ; creux : saturées, écartées) contre sa courbe ajustée gain × courbe Khepera II + décalage. Terminer enregistre l’étalonnage, que la connexion utilise.</translation>
    </message>
    <message>
        <source>Calibrate the Khepera&apos;s Sensors</source>
        <translation>Étalonner les capteurs du Khepera</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Étalonnage</translation>
    </message>
    <message>
        <source>&lt;p&gt;Every Khepera&apos;s IR sensors read differently, from one another and from the model the networks were evolved on. This wizard fits each sensor&apos;s gain and offset to the simulator&apos;s Khepera II curve from readings at known distances from a wall, and the ambient light baseline of each light sensor in open space (docs/calibration.md).&lt;/p&gt;&lt;p&gt;It takes %1 placements: six directions (so that every sensor faces the wall) at each of the distances 15, 20, 30, 40, 60 and 80 mm, then open space. The robot does not drive.&lt;/p&gt;&lt;p&gt;Robot: %2&lt;/p&gt;</source>
        <translation>&lt;p&gt;Les capteurs IR de chaque Khepera lisent différemment, entre eux et par rapport au modèle sur lequel les réseaux ont évolué. Cet assistant ajuste le gain et le décalage de chaque capteur sur la courbe Khepera II du simulateur à partir de lectures à des distances connues d’un mur, et la ligne de base de lumière ambiante de chaque capteur de lumière en espace libre (docs/calibration.md).&lt;/p&gt;&lt;p&gt;Il faut %1 placements : six directions (pour que chaque capteur fasse face au mur) à chacune des distances 15, 20, 30, 40, 60 et 80 mm, puis l’espace libre. Le robot ne roule pas.&lt;/p&gt;&lt;p&gt;Robot : %2&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Reads of every sensor at each placement; their mean is fitted</source>
        <translation>Lectures de chaque capteur à chaque placement ; leur moyenne est ajustée</translation>
    </message>
    <message>
        <source>&amp;Reads per placement:</source>
        <translation>&amp;Lectures par placement :</translation>
    </message>
    <message>
        <source>Distances are from the sensor; the body&apos;s edge is about 2.5 mm nearer the wall, so a ruler or a spacer block against the edge works. The robot does not drive.</source>
        <translation>Les distances sont mesurées depuis le capteur ; le bord du corps est environ 2,5 mm plus près du mur, une règle ou une cale contre le bord convient. Le robot ne roule pas.</translation>
    </message>
    <message>
        <source>&amp;Read sensors</source>
        <translation>&amp;Lire les capteurs</translation>
    </message>
    <message>
        <source>Back one &amp;step</source>
        <translation>Reculer d’une é&amp;tape</translation>
    </message>
    <message>
        <source>Show:</source>
        <translation>Afficher :</translation>
    </message>
    <message>
        <source>all IR sensors</source>
        <translation>tous les capteurs IR</translation>
    </message>
    <message>
        <source>IR sensor %1</source>
        <translation>capteur IR %1</translation>
    </message>
    <message>
        <source>sensor to wall (mm); open space drawn at %1</source>
        <translation>capteur–mur (mm) ; espace libre tracé à %1</translation>
    </message>
    <message>
        <source>IR reading (raw)</source>
        <translation>lecture IR (brute)</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>Gain</translation>
    </message>
    <message>
        <source>Offset</source>
        <translation>Décalage</translation>
    </message>
    <message>
        <source>RMS residual</source>
        <translation>Résidu RMS</translation>
    </message>
    <message>
        <source>Max residual</source>
        <translation>Résidu max.</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Points</translation>
    </message>
    <message>
        <source>Light baseline</source>
        <translation>Ligne de base lumière</translation>
    </message>
    <message>
        <source>IR %1</source>
        <translation>IR %1</translation>
    </message>
    <message>
        <source>Save as:</source>
        <translation>Enregistrer sous :</translation>
    </message>
    <message>
        <source>calibration file (.json)</source>
        <translation>fichier d’étalonnage (.json)</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Parcourir…</translation>
    </message>
    <message>
        <source>Save Calibration</source>
        <translation>Enregistrer l’étalonnage</translation>
    </message>
    <message>
        <source>Calibration (*.json)</source>
        <translation>Étalonnage (*.json)</translation>
    </message>
    <message>
        <source>The robot answered: %1</source>
        <translation>Le robot a répondu : %1</translation>
    </message>
    <message>
        <source>&amp;Reconnect</source>
        <translation>&amp;Reconnecter</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Connexion à %1…</translation>
    </message>
    <message>
        <source>All %1 placements read.</source>
        <translation>Les %1 placements sont lus.</translation>
    </message>
    <message>
        <source>Press Next for the fit.</source>
        <translation>Appuyez sur Suivant pour l’ajustement.</translation>
    </message>
    <message>
        <source>Step %1 of %2</source>
        <translation>Étape %1 sur %2</translation>
    </message>
    <message>
        <source>Place %1.</source>
        <translation>Placez %1.</translation>
    </message>
    <message>
        <source>nothing measured yet</source>
        <translation>rien de mesuré pour l’instant</translation>
    </message>
    <message>
        <source>IR %1 fit</source>
        <translation>IR %1 ajusté</translation>
    </message>
    <message>
        <source>IR %1 readings</source>
        <translation>IR %1 lectures</translation>
    </message>
</context>
<context>
    <name>arbib::ConnectionDialog</name>
    <message>
        <source>Pick a listed serial port or type a device path</source>
        <translation>Choisissez un port série de la liste ou tapez un chemin de périphérique</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Actualiser</translation>
    </message>
    <message>
        <source>List the serial ports again</source>
        <translation>Relister les ports série</translation>
    </message>
    <message>
        <source>&amp;Port:</source>
        <translation>&amp;Port :</translation>
    </message>
    <message>
        <source>%1 (default)</source>
        <translation>%1 (par défaut)</translation>
    </message>
    <message>
        <source>&amp;Baud rate:</source>
        <translation>&amp;Débit (bauds) :</translation>
    </message>
    <message>
        <source>&amp;Test</source>
        <translation>&amp;Tester</translation>
    </message>
    <message>
        <source>The robot answered: %1</source>
        <translation>Le robot a répondu : %1</translation>
    </message>
    <message>
        <source>Asking %1 for its version…</source>
        <translation>Demande de la version à %1…</translation>
    </message>
    <message>
        <source>Khepera II (fitted to the calibration table)</source>
        <translation>Khepera II (ajustée à la table d’étalonnage)</translation>
    </message>
    <message>
        <source>None (raw values)</source>
        <translation>Aucune (valeurs brutes)</translation>
    </message>
    <message>
        <source>How the robot&apos;s raw sensor values map to the values the network was evolved with (docs/serial.md)</source>
        <translation>Comment les valeurs brutes des capteurs du robot sont converties en valeurs avec lesquelles le réseau a été évolué (docs/serial.md)</translation>
    </message>
    <message>
        <source>File…</source>
        <translation>Fichier…</translation>
    </message>
    <message>
        <source>Use an arbib-calibration JSON file</source>
        <translation>Utiliser un fichier JSON arbib-calibration</translation>
    </message>
    <message>
        <source>&amp;Calibration:</source>
        <translation>É&amp;talonnage :</translation>
    </message>
    <message>
        <source> units (8 mm/s each)</source>
        <translation> unités (8 mm/s chacune)</translation>
    </message>
    <message>
        <source>The D speed sent at a full motor command</source>
        <translation>La vitesse D envoyée pour une commande moteur maximale</translation>
    </message>
    <message>
        <source>&amp;Maximum speed:</source>
        <translation>Vitesse &amp;maximale :</translation>
    </message>
    <message>
        <source>Calibration File</source>
        <translation>Fichier d’étalonnage</translation>
    </message>
    <message>
        <source>Calibration (*.json);;All files (*)</source>
        <translation>Étalonnage (*.json);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Ca&amp;librate…</source>
        <translation>Éta&amp;lonner…</translation>
    </message>
    <message>
        <source>Measure this robot&apos;s sensors at known distances from a wall and fit a calibration file (docs/calibration.md)</source>
        <translation>Mesurer les capteurs de ce robot à des distances connues d’un mur et ajuster un fichier d’étalonnage (docs/calibration.md)</translation>
    </message>
    <message>
        <source>Test abandoned for the calibration.</source>
        <translation>Test abandonné pour l’étalonnage.</translation>
    </message>
    <message>
        <source>Calibration saved to %1 and selected.</source>
        <translation>Étalonnage enregistré dans %1 et sélectionné.</translation>
    </message>
    <message>
        <source>Real Robot Connection</source>
        <translation>Connexion au robot réel</translation>
    </message>
    <message>
        <source>The serial port of the Khepera (mode 3 of the robot&apos;s mode switch) or of the e-puck (selector on 3; an e-puck 1 over Bluetooth is a port such as /dev/rfcomm0), or any device path, such as a pseudo-terminal made by &lt;tt&gt;arbib emulate --link /tmp/khepera&lt;/tt&gt;.</source>
        <translation>Le port série du Khepera (mode 3 du sélecteur de mode du robot) ou de l’e-puck (sélecteur sur 3 ; un e-puck 1 en Bluetooth est un port tel que /dev/rfcomm0), ou tout chemin de périphérique, tel qu’un pseudo-terminal créé par &lt;tt&gt;arbib emulate --link /tmp/khepera&lt;/tt&gt;.</translation>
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
        <translation>Le robot sur la ligne : son protocole, ses unités de vitesse et ses capteurs</translation>
    </message>
    <message>
        <source>&amp;Robot:</source>
        <translation>&amp;Robot :</translation>
    </message>
    <message>
        <source>Open the port, ask the robot for its version (Khepera B, e-puck V) and close</source>
        <translation>Ouvrir le port, demander sa version au robot (Khepera B, e-puck V) et fermer</translation>
    </message>
    <message>
        <source> steps/s (0.13 mm/s each)</source>
        <translation> pas/s (0,13 mm/s chacun)</translation>
    </message>
    <message>
        <source>An e-puck&apos;s readings are mapped by the e-puck model (docs/robot-model.md); no calibration file is used</source>
        <translation>Les lectures d’un e-puck sont converties par le modèle de l’e-puck (docs/robot-model.md) ; aucun fichier d’étalonnage n’est utilisé</translation>
    </message>
</context>
<context>
    <name>arbib::ControlLoop</name>
    <message>
        <source>%1 is not connected</source>
        <translation>%1 n’est pas connecté</translation>
    </message>
</context>
<context>
    <name>arbib::DiagramExport</name>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>Impossible d’écrire %1 : %2</translation>
    </message>
    <message>
        <source>Network diagram</source>
        <translation>Diagramme du réseau</translation>
    </message>
    <message>
        <source>Written by ARBIB Workbench</source>
        <translation>Écrit par ARBIB Workbench</translation>
    </message>
</context>
<context>
    <name>arbib::DiagramScene</name>
    <message>
        <source>Automatic layout</source>
        <translation>Disposition automatique</translation>
    </message>
    <message>
        <source>Synapse %1 is facilitatory: a facilitatory synapse can only act on a neuron-to-neuron synapse.</source>
        <translation>La synapse %1 est facilitatrice : une synapse facilitatrice ne peut agir que sur une synapse entre deux neurones.</translation>
    </message>
    <message>
        <source>Cannot add the facilitatory synapse: %1</source>
        <translation>Impossible d’ajouter la synapse facilitatrice : %1</translation>
    </message>
</context>
<context>
    <name>arbib::DisplayNames</name>
    <message>
        <source>sensory</source>
        <comment>neuron kind</comment>
        <translation>sensoriel</translation>
    </message>
    <message>
        <source>inter</source>
        <comment>neuron kind</comment>
        <translation>intermédiaire</translation>
    </message>
    <message>
        <source>reflex</source>
        <comment>neuron kind</comment>
        <translation>réflexe</translation>
    </message>
    <message>
        <source>motor</source>
        <comment>neuron kind</comment>
        <translation>moteur</translation>
    </message>
    <message>
        <source>IR</source>
        <comment>sensor type</comment>
        <translation>IR</translation>
    </message>
    <message>
        <source>light</source>
        <comment>sensor type</comment>
        <translation>lumière</translation>
    </message>
    <message>
        <source>bump</source>
        <comment>sensor type</comment>
        <translation>contact</translation>
    </message>
    <message>
        <source>direct</source>
        <comment>sensor mode</comment>
        <translation>direct</translation>
    </message>
    <message>
        <source>inverse</source>
        <comment>sensor mode</comment>
        <translation>inverse</translation>
    </message>
    <message>
        <source>left forward</source>
        <comment>motor role</comment>
        <translation>gauche avant</translation>
    </message>
    <message>
        <source>left reverse</source>
        <comment>motor role</comment>
        <translation>gauche arrière</translation>
    </message>
    <message>
        <source>right forward</source>
        <comment>motor role</comment>
        <translation>droite avant</translation>
    </message>
    <message>
        <source>right reverse</source>
        <comment>motor role</comment>
        <translation>droite arrière</translation>
    </message>
    <message>
        <source>wall</source>
        <comment>world object</comment>
        <translation>mur</translation>
    </message>
    <message>
        <source>brick</source>
        <comment>world object</comment>
        <translation>brique</translation>
    </message>
    <message>
        <source>lamp</source>
        <comment>world object</comment>
        <translation>lampe</translation>
    </message>
    <message>
        <source>cork</source>
        <comment>world object</comment>
        <translation>bouchon</translation>
    </message>
    <message>
        <source>rectangle</source>
        <comment>world object</comment>
        <translation>rectangle</translation>
    </message>
    <message>
        <source>KSim</source>
        <comment>contact model</comment>
        <translation>KSim</translation>
    </message>
    <message>
        <source>friction</source>
        <comment>contact model</comment>
        <translation>frottement</translation>
    </message>
    <message>
        <source>slide</source>
        <comment>contact model</comment>
        <translation>glissement</translation>
    </message>
    <message>
        <source>off</source>
        <comment>learning mode</comment>
        <translation>désactivé</translation>
    </message>
    <message>
        <source>Baldwinian</source>
        <comment>learning mode</comment>
        <translation>baldwinien</translation>
    </message>
    <message>
        <source>Lamarckian</source>
        <comment>learning mode</comment>
        <translation>lamarckien</translation>
    </message>
    <message>
        <source>wall-following</source>
        <comment>behaviour</comment>
        <translation>suivi de mur</translation>
    </message>
    <message>
        <source>circling</source>
        <comment>behaviour</comment>
        <translation>tourne en rond</translation>
    </message>
    <message>
        <source>stationary</source>
        <comment>behaviour</comment>
        <translation>immobile</translation>
    </message>
    <message>
        <source>phototaxis</source>
        <comment>behaviour</comment>
        <translation>phototaxie</translation>
    </message>
    <message>
        <source>other</source>
        <comment>behaviour</comment>
        <translation>autre</translation>
    </message>
</context>
<context>
    <name>arbib::EvolutionCheckpoint</name>
    <message>
        <source>expected a string of hexadecimal digits</source>
        <translation>une chaîne de chiffres hexadécimaux est attendue</translation>
    </message>
    <message>
        <source>%1 (config)</source>
        <translation>%1 (config)</translation>
    </message>
    <message>
        <source>expected 4 words</source>
        <translation>4 mots sont attendus</translation>
    </message>
    <message>
        <source>%1 individuals, the configuration says %2</source>
        <translation>%1 individus, la configuration en indique %2</translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <translation>%1 dans %2</translation>
    </message>
</context>
<context>
    <name>arbib::EvolutionConfig</name>
    <message>
        <source>unknown key</source>
        <translation>clé inconnue</translation>
    </message>
    <message>
        <source>expected a whole number</source>
        <translation>un nombre entier est attendu</translation>
    </message>
    <message>
        <source>expected a world name or file</source>
        <translation>un nom ou un fichier de monde est attendu</translation>
    </message>
    <message>
        <source>unknown constructive function</source>
        <translation>fonction constructive inconnue</translation>
    </message>
    <message>
        <source>expected &quot;world&quot;, &quot;random&quot; or &quot;away&quot;, found &quot;%1&quot;</source>
        <translation>&quot;world&quot;, &quot;random&quot; ou &quot;away&quot; attendu, trouvé &quot;%1&quot;</translation>
    </message>
    <message>
        <source>expected 20 numbers k0..k19, found %1</source>
        <translation>20 nombres k0..k19 attendus, %1 trouvés</translation>
    </message>
    <message>
        <source>expected a finite number within +-%1</source>
        <translation>un nombre fini entre -%1 et +%1 est attendu</translation>
    </message>
    <message>
        <source>expected &quot;ksim&quot;, &quot;friction&quot; or &quot;slide&quot;, found &quot;%1&quot;</source>
        <translation>&quot;ksim&quot;, &quot;friction&quot; ou &quot;slide&quot; attendu, trouvé &quot;%1&quot;</translation>
    </message>
    <message>
        <source>expected &quot;noisy&quot; or &quot;ksim&quot;, found &quot;%1&quot;</source>
        <translation>&quot;noisy&quot; ou &quot;ksim&quot; attendu, trouvé &quot;%1&quot;</translation>
    </message>
    <message>
        <source>expected &quot;off&quot;, &quot;baldwinian&quot; or &quot;lamarckian&quot;, found &quot;%1&quot;</source>
        <translation>&quot;off&quot;, &quot;baldwinian&quot; ou &quot;lamarckian&quot; attendu, trouvé &quot;%1&quot;</translation>
    </message>
    <message>
        <source>expected &quot;michel&quot; or &quot;khepera2&quot;</source>
        <translation>&quot;michel&quot; ou &quot;khepera2&quot; attendu</translation>
    </message>
    <message>
        <source>population must be at least 2</source>
        <translation>population doit valoir au moins 2</translation>
    </message>
    <message>
        <source>generations must be at least 1</source>
        <translation>generations doit valoir au moins 1</translation>
    </message>
    <message>
        <source>runs must be at least 1</source>
        <translation>runs doit valoir au moins 1</translation>
    </message>
    <message>
        <source>elite_count (%1) must be below the population (%2)</source>
        <translation>elite_count (%1) doit être inférieur à la population (%2)</translation>
    </message>
    <message>
        <source>seed must be below 2^53</source>
        <translation>seed doit être inférieur à 2^53</translation>
    </message>
    <message>
        <source>initial_operators_min must not exceed initial_operators_max</source>
        <translation>initial_operators_min ne doit pas dépasser initial_operators_max</translation>
    </message>
    <message>
        <source>operators.weight_min_mv must not exceed operators.weight_max_mv</source>
        <translation>operators.weight_min_mv ne doit pas dépasser operators.weight_max_mv</translation>
    </message>
    <message>
        <source>operators.delay_min_steps must not exceed operators.delay_max_steps</source>
        <translation>operators.delay_min_steps ne doit pas dépasser operators.delay_max_steps</translation>
    </message>
    <message>
        <source>operators.weights: at least one weight must be positive</source>
        <translation>operators.weights : au moins un poids doit être positif</translation>
    </message>
    <message>
        <source>expected &quot;shift&quot;, &quot;rank&quot; or &quot;sigma&quot;, found &quot;%1&quot;</source>
        <translation>&quot;shift&quot;, &quot;rank&quot; ou &quot;sigma&quot; attendu, &quot;%1&quot; trouvé</translation>
    </message>
    <message>
        <source>used only with &quot;selection&quot;: &quot;rank&quot;</source>
        <translation>utilisé seulement avec &quot;selection&quot;: &quot;rank&quot;</translation>
    </message>
    <message>
        <source>expected &quot;bump&quot;, &quot;saturated_ir&quot;, &quot;forfeit&quot; or &quot;saturated_no_drive&quot;, found &quot;%1&quot;</source>
        <translation>&quot;bump&quot;, &quot;saturated_ir&quot;, &quot;forfeit&quot; ou &quot;saturated_no_drive&quot; attendu, &quot;%1&quot; trouvé</translation>
    </message>
    <message>
        <source>expected &quot;khepera&quot; or &quot;epuck&quot;, found &quot;%1&quot;</source>
        <translation>&quot;khepera&quot; ou &quot;epuck&quot; attendu, &quot;%1&quot; trouvé</translation>
    </message>
</context>
<context>
    <name>arbib::EvolutionController</name>
    <message>
        <source>has no config.json, so it holds no evolution job</source>
        <translation>n’a pas de config.json et ne contient donc aucune tâche d’évolution</translation>
    </message>
</context>
<context>
    <name>arbib::EvolutionJob</name>
    <message>
        <source>cannot remove the earlier run</source>
        <translation>impossible de supprimer l’exécution précédente</translation>
    </message>
    <message>
        <source>evolution configuration</source>
        <translation>configuration de l’évolution</translation>
    </message>
    <message>
        <source>has no config.json, so it holds no evolution job to resume</source>
        <translation>ne contient pas de config.json, donc aucune tâche d’évolution à reprendre</translation>
    </message>
    <message>
        <source>the job was started with another configuration (hash %1, now %2); resume it with the same options, or use --force to start again</source>
        <translation>la tâche a été lancée avec une autre configuration (empreinte %1, maintenant %2) ; reprenez-la avec les mêmes options, ou utilisez --force pour recommencer</translation>
    </message>
    <message>
        <source>already exists and is not empty; use --resume to continue the job in it or --force to replace it</source>
        <translation>existe déjà et n’est pas vide ; utilisez --resume pour y poursuivre la tâche ou --force pour la remplacer</translation>
    </message>
    <message>
        <source>cannot create the directory</source>
        <translation>impossible de créer le dossier</translation>
    </message>
    <message>
        <source>belongs to another job or run (run %1, config hash %2)</source>
        <translation>appartient à une autre tâche ou exécution (exécution %1, empreinte de configuration %2)</translation>
    </message>
    <message>
        <source>the shared job has another configuration (hash %1, now %2)</source>
        <translation>la tâche partagée a une autre configuration (empreinte %1, ici %2)</translation>
    </message>
    <message>
        <source>already exists and is not empty; use --resume to continue the run or --force to replace it</source>
        <translation>existe déjà et n’est pas vide ; utilisez --resume pour continuer l’essai ou --force pour le remplacer</translation>
    </message>
    <message>
        <source>--run</source>
        <translation>--run</translation>
    </message>
    <message>
        <source>runs %1-%2 are not in the job&apos;s 0-%3</source>
        <translation>les essais %1-%2 ne sont pas dans les 0-%3 de la tâche</translation>
    </message>
</context>
<context>
    <name>arbib::EvolutionPanel</name>
    <message>
        <source>IR sensor %1 sum</source>
        <translation>somme du capteur IR %1</translation>
    </message>
    <message>
        <source>light sensor %1 sum</source>
        <translation>somme du capteur de lumière %1</translation>
    </message>
    <message>
        <source>left forward spikes</source>
        <translation>impulsions gauche avant</translation>
    </message>
    <message>
        <source>left reverse spikes</source>
        <translation>impulsions gauche arrière</translation>
    </message>
    <message>
        <source>right forward spikes</source>
        <translation>impulsions droite avant</translation>
    </message>
    <message>
        <source>right reverse spikes</source>
        <translation>impulsions droite arrière</translation>
    </message>
    <message>
        <source>Setup</source>
        <translation>Réglages</translation>
    </message>
    <message>
        <source>Progress</source>
        <translation>Progression</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Démarrer</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Arrêter</translation>
    </message>
    <message>
        <source>Resume a Job…</source>
        <translation>Reprendre une tâche…</translation>
    </message>
    <message>
        <source>Continue an interrupted job from its checkpoints</source>
        <translation>Poursuivre une tâche interrompue depuis ses points de reprise</translation>
    </message>
    <message>
        <source>Watch the best</source>
        <translation>Suivre le meilleur</translation>
    </message>
    <message>
        <source>Each generation&apos;s best network drives the robot in the arena</source>
        <translation>Le meilleur réseau de chaque génération pilote le robot dans l’arène</translation>
    </message>
    <message>
        <source>Idle</source>
        <translation>Inactif</translation>
    </message>
    <message>
        <source>Control steps of 30 ms per trial</source>
        <translation>Pas de contrôle de 30 ms par essai</translation>
    </message>
    <message>
        <source>A built-in world, or the path of a world file</source>
        <translation>Un monde intégré, ou le chemin d’un fichier de monde</translation>
    </message>
    <message>
        <source>all cores (%1)</source>
        <translation>tous les cœurs (%1)</translation>
    </message>
    <message>
        <source>Population</source>
        <translation>Population</translation>
    </message>
    <message>
        <source>Generations</source>
        <translation>Générations</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>Exécutions</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Graine</translation>
    </message>
    <message>
        <source>Steps per trial</source>
        <translation>Pas par essai</translation>
    </message>
    <message>
        <source>World</source>
        <translation>Monde</translation>
    </message>
    <message>
        <source>Threads</source>
        <translation>Fils</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Output Directory</source>
        <translation>Répertoire de sortie</translation>
    </message>
    <message>
        <source>Output</source>
        <translation>Sortie</translation>
    </message>
    <message>
        <source>Fitness coefficients k0..k19</source>
        <translation>Coefficients de fitness k0..k19</translation>
    </message>
    <message>
        <source>value</source>
        <translation>valeur</translation>
    </message>
    <message>
        <source>weighs</source>
        <translation>pondère</translation>
    </message>
    <message>
        <source>Obstacle-avoidance defaults</source>
        <translation>Valeurs par défaut (évitement d’obstacles)</translation>
    </message>
    <message>
        <source>fitness a_j</source>
        <translation>fitness a_j</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>moyenne</translation>
    </message>
    <message>
        <source>min</source>
        <translation>min</translation>
    </message>
    <message>
        <source>mean size</source>
        <translation>taille moyenne</translation>
    </message>
    <message>
        <source>neurons</source>
        <translation>neurones</translation>
    </message>
    <message>
        <source>synapses</source>
        <translation>synapses</translation>
    </message>
    <message>
        <source>Load Best into Editor</source>
        <translation>Charger le meilleur dans l’éditeur</translation>
    </message>
    <message>
        <source>evolution settings</source>
        <translation>réglages de l’évolution</translation>
    </message>
    <message>
        <source>Cannot start the evolution</source>
        <translation>Impossible de lancer l’évolution</translation>
    </message>
    <message>
        <source>Resume an Evolution Job</source>
        <translation>Reprendre une tâche d’évolution</translation>
    </message>
    <message>
        <source>Cannot resume the job</source>
        <translation>Impossible de reprendre la tâche</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Reprendre</translation>
    </message>
    <message>
        <source>Running in %1</source>
        <translation>En cours dans %1</translation>
    </message>
    <message>
        <source>Pausing after the evaluation in progress…</source>
        <translation>Pause après l’évaluation en cours…</translation>
    </message>
    <message>
        <source>Paused; the job continues from its last checkpoint on Resume.</source>
        <translation>En pause ; la tâche reprendra depuis son dernier point de reprise.</translation>
    </message>
    <message>
        <source>Stopping…</source>
        <translation>Arrêt…</translation>
    </message>
    <message>
        <source>run %1/%2, generation %3/%4</source>
        <translation>exécution %1/%2, génération %3/%4</translation>
    </message>
    <message>
        <source>Generation %1: best %2, mean %3, %4 s</source>
        <translation>Génération %1 : meilleur %2, moyenne %3, %4 s</translation>
    </message>
    <message>
        <source>best of generation %1</source>
        <translation>meilleur de la génération %1</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Échec : %1</translation>
    </message>
    <message>
        <source>Evolution failed</source>
        <translation>L’évolution a échoué</translation>
    </message>
    <message>
        <source>Finished; the files are in %1</source>
        <translation>Terminé ; les fichiers sont dans %1</translation>
    </message>
    <message>
        <source>Stopped; &quot;Resume a Job…&quot; continues it from %1</source>
        <translation>Arrêtée ; « Reprendre une tâche… » la poursuit depuis %1</translation>
    </message>
    <message>
        <source>Cannot open the network</source>
        <translation>Impossible d’ouvrir le réseau</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>Désactivé</translation>
    </message>
    <message>
        <source>Baldwinian</source>
        <translation>Baldwinien</translation>
    </message>
    <message>
        <source>Lamarckian</source>
        <translation>Lamarckien</translation>
    </message>
    <message>
        <source>Plastic synapses are frozen at their baselines (the paper&apos;s condition)</source>
        <translation>Les synapses plastiques restent figées à leur valeur de base (la condition de l’article)</translation>
    </message>
    <message>
        <source>Plastic synapses learn during each trial; what is learned is not inherited</source>
        <translation>Les synapses plastiques apprennent pendant chaque essai ; ce qui est appris n’est pas hérité</translation>
    </message>
    <message>
        <source>Plastic synapses learn, and the efficacies learned in the last trial become the genome&apos;s baselines</source>
        <translation>Les synapses plastiques apprennent, et les efficacités apprises au dernier essai deviennent les valeurs de base du génome</translation>
    </message>
    <message>
        <source>learning: off</source>
        <translation>apprentissage : désactivé</translation>
    </message>
    <message>
        <source>learning: baldwinian</source>
        <translation>apprentissage : baldwinien</translation>
    </message>
    <message>
        <source>learning: lamarckian</source>
        <translation>apprentissage : lamarckien</translation>
    </message>
    <message>
        <source>Ontogenetic learning of the plastic synapses during each evaluation</source>
        <translation>Apprentissage ontogénétique des synapses plastiques pendant chaque évaluation</translation>
    </message>
    <message>
        <source>Learning</source>
        <translation>Apprentissage</translation>
    </message>
    <message>
        <source>generation of the run</source>
        <translation>génération de l&apos;exécution</translation>
    </message>
    <message>
        <source>mean of runs</source>
        <translation>moyenne des exécutions</translation>
    </message>
    <message>
        <source>the remembered evolution setup</source>
        <translation>la configuration d&apos;évolution mémorisée</translation>
    </message>
    <message>
        <source>The output folder holds files</source>
        <translation>Le dossier de sortie contient des fichiers</translation>
    </message>
    <message>
        <source>%1 already holds files.</source>
        <translation>%1 contient déjà des fichiers.</translation>
    </message>
    <message>
        <source>Start the job in a new folder beside it, or replace the files with the new job?</source>
        <translation>Lancer la tâche dans un nouveau dossier à côté, ou remplacer les fichiers par la nouvelle tâche ?</translation>
    </message>
    <message>
        <source>Use a New Folder</source>
        <translation>Utiliser un nouveau dossier</translation>
    </message>
    <message>
        <source>Replace the Files</source>
        <translation>Remplacer les fichiers</translation>
    </message>
    <message>
        <source>run %1 best</source>
        <translation>meilleur de l&apos;exécution %1</translation>
    </message>
    <message>
        <source>neurons (run %1)</source>
        <translation>neurones (exécution %1)</translation>
    </message>
    <message>
        <source>synapses (run %1)</source>
        <translation>synapses (exécution %1)</translation>
    </message>
    <message>
        <source>runs %1–%2</source>
        <translation>exécutions %1–%2</translation>
    </message>
    <message>
        <source>Watch a Job Directory…</source>
        <translation>Suivre un dossier de tâche…</translation>
    </message>
    <message>
        <source>Follow a job another process writes (a terminal, a cluster): read-only, the charts grow with its files</source>
        <translation>Suivre une tâche qu’un autre processus écrit (un terminal, une grappe) : en lecture seule, les graphiques croissent avec ses fichiers</translation>
    </message>
    <message>
        <source>Stop Watching</source>
        <translation>Arrêter le suivi</translation>
    </message>
    <message>
        <source>Watch an Evolution Job Directory</source>
        <translation>Suivre un dossier de tâche d’évolution</translation>
    </message>
    <message>
        <source>Cannot watch the job</source>
        <translation>Impossible de suivre la tâche</translation>
    </message>
    <message>
        <source>An evolution runs in this workbench: stop it first.</source>
        <translation>Une évolution tourne dans cet atelier : arrêtez-la d’abord.</translation>
    </message>
    <message>
        <source>%1 is not a directory.</source>
        <translation>%1 n’est pas un dossier.</translation>
    </message>
    <message>
        <source>watching</source>
        <translation>suivi</translation>
    </message>
    <message>
        <source>Stopped watching %1 (%2 generations read)</source>
        <translation>Suivi de %1 arrêté (%2 générations lues)</translation>
    </message>
    <message>
        <source>Stopped watching %1: %2</source>
        <translation>Suivi de %1 arrêté : %2</translation>
    </message>
    <message>
        <source>%1 of %2 generations</source>
        <translation>%1 générations sur %2</translation>
    </message>
    <message>
        <source>Watching %1 (read-only): no generation written yet</source>
        <translation>Suivi de %1 (lecture seule) : aucune génération écrite pour l’instant</translation>
    </message>
    <message>
        <source>Watching %1 (read-only): run %2, generation %3, best %4</source>
        <translation>Suivi de %1 (lecture seule) : essai %2, génération %3, meilleur %4</translation>
    </message>
    <message>
        <source>best of generation %1 of run %2</source>
        <translation>meilleur de la génération %1 de l’essai %2</translation>
    </message>
</context>
<context>
    <name>arbib::EvolutionSweep</name>
    <message>
        <source>unknown key</source>
        <translation>clé inconnue</translation>
    </message>
    <message>
        <source>expected at least one seed</source>
        <translation>au moins une graine attendue</translation>
    </message>
    <message>
        <source>expected a whole number from 0 to 2^53-1</source>
        <translation>entier de 0 à 2^53-1 attendu</translation>
    </message>
    <message>
        <source>seed listed twice</source>
        <translation>graine listée deux fois</translation>
    </message>
    <message>
        <source>expected at least one configuration</source>
        <translation>au moins une configuration attendue</translation>
    </message>
    <message>
        <source>unknown key (expected name, set)</source>
        <translation>clé inconnue (attendu : name, set)</translation>
    </message>
    <message>
        <source>expected letters, digits, &apos;.&apos;, &apos;_&apos; or &apos;-&apos; (a directory name)</source>
        <translation>lettres, chiffres, &apos;.&apos;, &apos;_&apos; ou &apos;-&apos; attendus (un nom de dossier)</translation>
    </message>
    <message>
        <source>name used twice</source>
        <translation>nom utilisé deux fois</translation>
    </message>
    <message>
        <source>already exists and is not empty</source>
        <translation>existe déjà et n’est pas vide</translation>
    </message>
    <message>
        <source>cannot create the directory</source>
        <translation>impossible de créer le dossier</translation>
    </message>
</context>
<context>
    <name>arbib::Export</name>
    <message>
        <source>at synapses[%1].plastic: synapse %2 is plastic (docs/learning.md); the %3 export has no plastic synapse of this model and writes nothing rather than a different network</source>
        <translation>à synapses[%1].plastic : la synapse %2 est plastique (docs/learning.md) ; l’export %3 n’a pas de synapse plastique de ce modèle et n’écrit rien plutôt qu’un réseau différent</translation>
    </message>
    <message>
        <source>at synapses[%1].post_synapse: synapse %2 is facilitatory (synapse on synapse %3, docs/learning.md); the %4 export cannot represent a synapse onto a synapse and writes nothing rather than a different network</source>
        <translation>à synapses[%1].post_synapse : la synapse %2 est facilitatrice (synapse sur la synapse %3, docs/learning.md) ; l’export %4 ne peut pas représenter une synapse sur une synapse et n’écrit rien plutôt qu’un réseau différent</translation>
    </message>
</context>
<context>
    <name>arbib::Files</name>
    <message>
        <source>cannot open for writing: %1</source>
        <translation>impossible d’ouvrir en écriture : %1</translation>
    </message>
    <message>
        <source>write failed: %1</source>
        <translation>échec de l’écriture : %1</translation>
    </message>
    <message>
        <source>could not be saved: %1</source>
        <translation>n’a pas pu être enregistré : %1</translation>
    </message>
    <message>
        <source>cannot open: %1</source>
        <translation>impossible d’ouvrir : %1</translation>
    </message>
    <message>
        <source>file is %1 bytes, larger than the %2-byte limit</source>
        <translation>le fichier fait %1 octets, plus que la limite de %2 octets</translation>
    </message>
    <message>
        <source>cannot remove this left-over temporary file</source>
        <translation>impossible de supprimer ce fichier temporaire resté d’une écriture interrompue</translation>
    </message>
</context>
<context>
    <name>arbib::GenerationListModel</name>
    <message>
        <source>run %1, generation %2: best %3</source>
        <translation>exécution %1, génération %2 : meilleur %3</translation>
    </message>
</context>
<context>
    <name>arbib::HelpDialogs</name>
    <message>
        <source>ARBIB Workbench user guide</source>
        <translation>Guide de l&apos;utilisateur d&apos;ARBIB Workbench</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Keyboard shortcuts&lt;/h3&gt;&lt;p&gt;They work wherever the focus is in the window; in a text or number field Ctrl+Z first commits what was typed, then undoes it. In the network diagram: Ctrl+wheel zooms, Delete removes the selection.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Raccourcis clavier&lt;/h3&gt;&lt;p&gt;Ils fonctionnent quel que soit l&apos;élément qui a le focus dans la fenêtre ; dans un champ de texte ou de nombre, Ctrl+Z valide d&apos;abord ce qui a été tapé, puis l&apos;annule. Dans le diagramme du réseau : Ctrl+molette zoome, Suppr efface la sélection.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Raccourcis clavier</translation>
    </message>
    <message>
        <source>Getting started</source>
        <translation>Premiers pas</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Getting started&lt;/h3&gt;&lt;ol&gt;&lt;li&gt;&lt;b&gt;Start&lt;/b&gt; (Space) runs the example network, French &amp;amp; Damper&apos;s Figure 2, in the arena: watch the robot, the spikes in the Plots dock and the neurons flashing in the Network dock.&lt;/li&gt;&lt;li&gt;Edit the network while it runs: drag from one neuron to another to connect them, select a synapse to change its weight, right-click for more. Every edit is undoable (Ctrl+Z) and the plots mark it on their time axis.&lt;/li&gt;&lt;li&gt;Edit the world with the World Editor toolbar, or choose another built-in world.&lt;/li&gt;&lt;li&gt;Evolve networks in the Evolution dock (tabbed with the plots): Start, then tick &lt;i&gt;Watch the best&lt;/i&gt; to see each generation&apos;s best drive the robot.&lt;/li&gt;&lt;li&gt;With a Khepera or an e-puck on a serial port, switch from Simulated Robot to Real Robot.&lt;/li&gt;&lt;/ol&gt;&lt;p&gt;Help &amp;gt; User Guide has the whole story; Help &amp;gt; Keyboard Shortcuts lists the keys.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Premiers pas&lt;/h3&gt;&lt;ol&gt;&lt;li&gt;&lt;b&gt;Démarrer&lt;/b&gt; (Espace) lance le réseau d&apos;exemple, la figure 2 de French &amp;amp; Damper, dans l&apos;arène : regardez le robot, les impulsions dans le dock Graphiques et les neurones qui s&apos;allument dans le dock Réseau.&lt;/li&gt;&lt;li&gt;Modifiez le réseau pendant qu&apos;il tourne : tirez d&apos;un neurone à un autre pour les relier, sélectionnez une synapse pour changer son poids, clic droit pour le reste. Chaque modification s&apos;annule (Ctrl+Z) et les graphiques la marquent sur leur axe du temps.&lt;/li&gt;&lt;li&gt;Modifiez le monde avec la barre d&apos;outils de l&apos;éditeur de monde, ou choisissez un autre monde intégré.&lt;/li&gt;&lt;li&gt;Faites évoluer des réseaux dans le dock Évolution (en onglet avec les graphiques) : Démarrer, puis cochez &lt;i&gt;Suivre le meilleur&lt;/i&gt; pour voir le meilleur de chaque génération conduire le robot.&lt;/li&gt;&lt;li&gt;Avec un Khepera ou un e-puck sur un port série, passez de Robot simulé à Robot réel.&lt;/li&gt;&lt;/ol&gt;&lt;p&gt;Aide &amp;gt; Guide de l&apos;utilisateur raconte tout ; Aide &amp;gt; Raccourcis clavier donne les touches.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>arbib::JobDirectoryFollower</name>
    <message>
        <source>the line at byte %1 is not a statistics row: &quot;%2&quot;</source>
        <translation>la ligne à l’octet %1 n’est pas une ligne de statistiques : &quot;%2&quot;</translation>
    </message>
</context>
<context>
    <name>arbib::JsonReader</name>
    <message>
        <source>a boolean</source>
        <translation>un booléen</translation>
    </message>
    <message>
        <source>a number</source>
        <translation>un nombre</translation>
    </message>
    <message>
        <source>a string</source>
        <translation>une chaîne</translation>
    </message>
    <message>
        <source>an array</source>
        <translation>un tableau</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>un objet</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>rien</translation>
    </message>
    <message>
        <source>at %1: %2</source>
        <translation>dans %1 : %2</translation>
    </message>
    <message>
        <source>invalid JSON at line %1, column %2: %3</source>
        <translation>JSON invalide à la ligne %1, colonne %2 : %3</translation>
    </message>
    <message>
        <source>expected a JSON object at the top level</source>
        <translation>un objet JSON est attendu au niveau supérieur</translation>
    </message>
    <message>
        <source>expected &quot;%1&quot;, found %2</source>
        <translation>&quot;%1&quot; attendu, trouvé %2</translation>
    </message>
    <message>
        <source>format version %1 is newer than this program reads (up to %2)</source>
        <translation>la version de format %1 est plus récente que ce que lit ce programme (jusqu’à %2)</translation>
    </message>
    <message>
        <source>expected an object, found %1</source>
        <translation>un objet est attendu, trouvé %1</translation>
    </message>
    <message>
        <source>expected an array, found %1</source>
        <translation>un tableau est attendu, trouvé %1</translation>
    </message>
    <message>
        <source>%1 entries, more than the limit of %2</source>
        <translation>%1 entrées, plus que la limite de %2</translation>
    </message>
    <message>
        <source>expected a number, found %1</source>
        <translation>un nombre est attendu, trouvé %1</translation>
    </message>
    <message>
        <source>expected a finite number</source>
        <translation>un nombre fini est attendu</translation>
    </message>
    <message>
        <source>%1 is out of range [%2, %3]</source>
        <translation>%1 est hors de l’intervalle [%2, %3]</translation>
    </message>
    <message>
        <source>expected a whole number, found %1</source>
        <translation>un nombre entier est attendu, trouvé %1</translation>
    </message>
    <message>
        <source>expected a string, found %1</source>
        <translation>une chaîne est attendue, trouvé %1</translation>
    </message>
    <message>
        <source>expected true or false, found %1</source>
        <translation>true ou false attendu, trouvé %1</translation>
    </message>
</context>
<context>
    <name>arbib::LivePlots</name>
    <message>
        <source>time (s)</source>
        <translation>temps (s)</translation>
    </message>
    <message>
        <source>neuron</source>
        <translation>neurone</translation>
    </message>
    <message>
        <source>V (mV)</source>
        <translation>V (mV)</translation>
    </message>
    <message>
        <source>sensor</source>
        <translation>capteur</translation>
    </message>
    <message>
        <source>Window</source>
        <translation>Fenêtre</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Traced Neurons</source>
        <translation>Neurones tracés</translation>
    </message>
    <message>
        <source>Sensors</source>
        <translation>Capteurs</translation>
    </message>
    <message>
        <source>IR proximity</source>
        <translation>Proximité IR</translation>
    </message>
    <message>
        <source>Ambient light</source>
        <translation>Lumière ambiante</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Exporter…</translation>
    </message>
    <message>
        <source>Save the plots as PNG or PDF</source>
        <translation>Enregistrer les courbes en PNG ou PDF</translation>
    </message>
    <message>
        <source>wheel (mm/s)</source>
        <translation>roue (mm/s)</translation>
    </message>
    <message>
        <source>left wheel</source>
        <translation>roue gauche</translation>
    </message>
    <message>
        <source>right wheel</source>
        <translation>roue droite</translation>
    </message>
    <message>
        <source>%1 (#%2)</source>
        <translation>%1 (n° %2)</translation>
    </message>
    <message>
        <source>IR (0..1023)</source>
        <translation>IR (0..1023)</translation>
    </message>
    <message>
        <source>light (raw)</source>
        <translation>lumière (brute)</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>Impossible d’écrire %1 : %2</translation>
    </message>
    <message>
        <source>ARBIB live plots</source>
        <translation>Courbes en direct ARBIB</translation>
    </message>
    <message>
        <source>Export Plots</source>
        <translation>Exporter les courbes</translation>
    </message>
    <message>
        <source>PDF documents (*.pdf);;PNG pictures (*.png)</source>
        <translation>Documents PDF (*.pdf);;Images PNG (*.png)</translation>
    </message>
    <message>
        <source>Cannot export the plots</source>
        <translation>Impossible d’exporter les courbes</translation>
    </message>
    <message>
        <source>efficacy (mV)</source>
        <translation>efficacité (mV)</translation>
    </message>
    <message>
        <source>Plotted Synapses</source>
        <translation>Synapses tracées</translation>
    </message>
    <message>
        <source>The plastic synapses whose efficacy is plotted</source>
        <translation>Les synapses plastiques dont l’efficacité est tracée</translation>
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
        <translation>%1 (supprimé)</translation>
    </message>
</context>
<context>
    <name>arbib::MainWindow</name>
    <message>
        <source>(unnamed world)</source>
        <translation>(monde sans nom)</translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation>&amp;Démarrer</translation>
    </message>
    <message>
        <source>Start or pause the simulation (Space)</source>
        <translation>Démarrer ou mettre en pause la simulation (Espace)</translation>
    </message>
    <message>
        <source>S&amp;tep</source>
        <translation>&amp;Pas</translation>
    </message>
    <message>
        <source>Advance one control step (.)</source>
        <translation>Avancer d’un pas de contrôle (.)</translation>
    </message>
    <message>
        <source>&amp;Reset</source>
        <translation>&amp;Réinitialiser</translation>
    </message>
    <message>
        <source>Robot back to the start, network at rest, counters to zero (Ctrl+R)</source>
        <translation>Robot au départ, réseau au repos, compteurs à zéro (Ctrl+R)</translation>
    </message>
    <message>
        <source>Open &amp;Network...</source>
        <translation>Ouvrir un &amp;réseau…</translation>
    </message>
    <message>
        <source>Open &amp;World...</source>
        <translation>Ouvrir un &amp;monde…</translation>
    </message>
    <message>
        <source>Open an ARBIB world (.json) or import a Khepera Simulator world (.world)</source>
        <translation>Ouvrir un monde ARBIB (.json) ou importer un monde du Khepera Simulator (.world)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <source>&amp;Fit to Window</source>
        <translation>&amp;Ajuster à la fenêtre</translation>
    </message>
    <message>
        <source>Show &amp;Trail</source>
        <translation>Afficher la &amp;trace</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <source>New &amp;World</source>
        <translation>Nouveau &amp;monde</translation>
    </message>
    <message>
        <source>Save World</source>
        <translation>Enregistrer le monde</translation>
    </message>
    <message>
        <source>Save World As…</source>
        <translation>Enregistrer le monde sous…</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Fichiers &amp;récents</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>É&amp;dition</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rétablir</translation>
    </message>
    <message>
        <source>Automatic &amp;Layout of the Diagram</source>
        <translation>&amp;Disposition automatique du diagramme</translation>
    </message>
    <message>
        <source>&amp;Simulation</source>
        <translation>&amp;Simulation</translation>
    </message>
    <message>
        <source>&amp;World</source>
        <translation>&amp;Monde</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Aide</translation>
    </message>
    <message>
        <source>&amp;About ARBIB Workbench</source>
        <translation>À &amp;propos d’ARBIB Workbench</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Langue</translation>
    </message>
    <message>
        <source>System Default</source>
        <translation>Langue du système</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Langue</translation>
    </message>
    <message>
        <source>The language changes when the workbench is restarted.</source>
        <translation>La langue changera au prochain démarrage.</translation>
    </message>
    <message>
        <source>Simulation</source>
        <translation>Simulation</translation>
    </message>
    <message>
        <source> Speed </source>
        <translation> Vitesse </translation>
    </message>
    <message>
        <source>Simulated time per wall-clock second</source>
        <translation>Temps simulé par seconde réelle</translation>
    </message>
    <message>
        <source>Real time ×1</source>
        <translation>Temps réel ×1</translation>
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
        <translation>Aussi vite que possible</translation>
    </message>
    <message>
        <source> World </source>
        <translation> Monde </translation>
    </message>
    <message>
        <source>Built-in worlds, and the world files opened so far</source>
        <translation>Mondes intégrés et fichiers de monde ouverts jusqu’ici</translation>
    </message>
    <message>
        <source>World Editor</source>
        <translation>Éditeur de monde</translation>
    </message>
    <message>
        <source>Evolution</source>
        <translation>Évolution</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <source>Network</source>
        <translation>Réseau</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Courbes</translation>
    </message>
    <message>
        <source>Running: the edited network</source>
        <translation>En marche : le réseau édité</translation>
    </message>
    <message>
        <source>Running: %1</source>
        <translation>En marche : %1</translation>
    </message>
    <message>
        <source>Network loaded from %1</source>
        <translation>Réseau chargé depuis %1</translation>
    </message>
    <message>
        <source>Cannot open the network</source>
        <translation>Impossible d’ouvrir le réseau</translation>
    </message>
    <message>
        <source>Cannot open the world</source>
        <translation>Impossible d’ouvrir le monde</translation>
    </message>
    <message>
        <source>untitled</source>
        <translation>sans titre</translation>
    </message>
    <message>
        <source>Cannot save the world</source>
        <translation>Impossible d’enregistrer le monde</translation>
    </message>
    <message>
        <source>ARBIB worlds (*.json)</source>
        <translation>Mondes ARBIB (*.json)</translation>
    </message>
    <message>
        <source>Sensors: Distance</source>
        <translation>Capteurs : distance</translation>
    </message>
    <message>
        <source>Sensors: Light</source>
        <translation>Capteurs : lumière</translation>
    </message>
    <message>
        <source>Sensors: None</source>
        <translation>Capteurs : aucun</translation>
    </message>
    <message>
        <source>What the labels around the robot show: IR distance, ambient light or nothing (D)</source>
        <translation>Ce que montrent les étiquettes autour du robot : distance IR, lumière ambiante ou rien (D)</translation>
    </message>
    <message>
        <source>Open Network</source>
        <translation>Ouvrir un réseau</translation>
    </message>
    <message>
        <source>ARBIB networks (*.json);;All files (*)</source>
        <translation>Réseaux ARBIB (*.json);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Open World</source>
        <translation>Ouvrir un monde</translation>
    </message>
    <message>
        <source>Worlds (*.json *.world);;ARBIB worlds (*.json);;Khepera Simulator worlds (*.world);;All files (*)</source>
        <translation>Mondes (*.json *.world);;Mondes ARBIB (*.json);;Mondes du Khepera Simulator (*.world);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Step %1</source>
        <translation>Pas %1</translation>
    </message>
    <message>
        <source>t = %1 s</source>
        <translation>t = %1 s</translation>
    </message>
    <message>
        <source>Collisions: %1 steps (touching)</source>
        <translation>Collisions : %1 pas (contact)</translation>
    </message>
    <message>
        <source>Collisions: %1 steps</source>
        <translation>Collisions : %1 pas</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>En marche</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>En pause</translation>
    </message>
    <message>
        <source>ARBIB Workbench</source>
        <translation>ARBIB Workbench</translation>
    </message>
    <message>
        <source> — world %1</source>
        <translation> — monde %1</translation>
    </message>
    <message>
        <source> — network %1</source>
        <translation> — réseau %1</translation>
    </message>
    <message>
        <source>Network: %1</source>
        <translation>Réseau : %1</translation>
    </message>
    <message>
        <source>World: %1</source>
        <translation>Monde : %1</translation>
    </message>
    <message>
        <source>Unsaved network</source>
        <translation>Réseau non enregistré</translation>
    </message>
    <message>
        <source>About ARBIB Workbench</source>
        <translation>À propos d’ARBIB Workbench</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;ARBIB Workbench&lt;/b&gt; %1&lt;/p&gt;&lt;p&gt;Evolves, runs and shows spiking nervous systems for a simulated Khepera robot, after French &amp;amp; Damper, GECCO 2001, in the spirit of Michel&apos;s Khepera Simulator.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;ARBIB Workbench&lt;/b&gt; %1&lt;/p&gt;&lt;p&gt;Fait évoluer, exécute et montre des systèmes nerveux de neurones impulsionnels pour un robot Khepera simulé, d’après French &amp;amp; Damper, GECCO 2001, dans l’esprit du Khepera Simulator de Michel.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>St&amp;op</source>
        <translation>&amp;Arrêter</translation>
    </message>
    <message>
        <source>End the run: the real robot stops (D,0,0) and the next Start is a new run from the start pose; the simulation pauses and resets</source>
        <translation>Terminer l&apos;essai : le robot réel s&apos;arrête (D,0,0) et le prochain Démarrer commence un nouvel essai depuis la pose de départ ; la simulation se met en pause et revient au départ</translation>
    </message>
    <message>
        <source>The network drives the simulated Khepera in the arena</source>
        <translation>Le réseau pilote le Khepera simulé dans l&apos;arène</translation>
    </message>
    <message>
        <source>The network drives a real Khepera over its serial link (the last connection settings, or the connection dialog)</source>
        <translation>Le réseau pilote un Khepera réel par sa liaison série (derniers réglages de connexion, ou la boîte de dialogue de connexion)</translation>
    </message>
    <message>
        <source>&amp;Connection…</source>
        <translation>&amp;Connexion…</translation>
    </message>
    <message>
        <source>Serial port and baud rate of the real Khepera</source>
        <translation>Port série et débit du Khepera réel</translation>
    </message>
    <message>
        <source>&amp;Robot</source>
        <translation>&amp;Robot</translation>
    </message>
    <message>
        <source>The network has unsaved changes. Save them first?</source>
        <translation>Le réseau a des modifications non enregistrées. Les enregistrer d&apos;abord ?</translation>
    </message>
    <message>
        <source>Unsaved world</source>
        <translation>Monde non enregistré</translation>
    </message>
    <message>
        <source>The world has unsaved changes. Save them first?</source>
        <translation>Le monde a des modifications non enregistrées. Les enregistrer d&apos;abord ?</translation>
    </message>
    <message>
        <source>Start or pause the real robot (Space); pausing stops its motors</source>
        <translation>Démarrer ou mettre en pause le robot réel (Espace) ; la pause arrête ses moteurs</translation>
    </message>
    <message>
        <source>Simulated Khepera</source>
        <translation>Khepera simulé</translation>
    </message>
    <message>
        <source>Real Khepera: connected, %1 Hz, %2</source>
        <translation>Khepera réel : connecté, %1 Hz, %2</translation>
    </message>
    <message>
        <source>Real Khepera: connected, %1</source>
        <translation>Khepera réel : connecté, %1</translation>
    </message>
    <message>
        <source>Real Khepera: connecting to %1…</source>
        <translation>Khepera réel : connexion à %1…</translation>
    </message>
    <message>
        <source>Real Khepera: disconnected</source>
        <translation>Khepera réel : déconnecté</translation>
    </message>
    <message>
        <source>Real Khepera: disconnected; error: %1</source>
        <translation>Khepera réel : déconnecté ; erreur : %1</translation>
    </message>
    <message>
        <source>; last error: %1</source>
        <translation> ; dernière erreur : %1</translation>
    </message>
    <message>
        <source>Collisions: not measured on the real robot</source>
        <translation>Collisions : non mesurées sur le robot réel</translation>
    </message>
    <message>
        <source>Real Khepera not connected: %1</source>
        <translation>Khepera réel non connecté : %1</translation>
    </message>
    <message>
        <source>&amp;Contact Model</source>
        <translation>Modèle de &amp;contact</translation>
    </message>
    <message>
        <source>&amp;KSim (front hit stops, side hit pushes back)</source>
        <translation>&amp;KSim (choc frontal : arrêt ; choc latéral : recul)</translation>
    </message>
    <message>
        <source>&amp;Friction (Coulomb)</source>
        <translation>&amp;Frottement (Coulomb)</translation>
    </message>
    <message>
        <source>&amp;Slide (frictionless, earlier releases)</source>
        <translation>&amp;Glissement (sans frottement, versions précédentes)</translation>
    </message>
    <message>
        <source>Reset &amp;Learning</source>
        <translation>Réinitialiser l’&amp;apprentissage</translation>
    </message>
    <message>
        <source>Plastic synapses back to their baselines; the robot keeps its place and the run goes on</source>
        <translation>Les synapses plastiques reviennent à leur valeur de base ; le robot reste en place et la simulation continue</translation>
    </message>
    <message>
        <source>Learning reset: the plastic synapses are back at their baselines</source>
        <translation>Apprentissage réinitialisé : les synapses plastiques sont revenues à leur valeur de base</translation>
    </message>
    <message>
        <source>The diagram shows the watched best, read-only: Show Edited Network first</source>
        <translation>Le diagramme montre le meilleur regardé, en lecture seule : affichez d&apos;abord le réseau édité</translation>
    </message>
    <message>
        <source>&amp;User Guide</source>
        <translation>&amp;Guide de l&apos;utilisateur</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Raccourcis clavier</translation>
    </message>
    <message>
        <source>&amp;Getting Started</source>
        <translation>&amp;Premiers pas</translation>
    </message>
    <message>
        <source>Undo %1</source>
        <translation>Annuler %1</translation>
    </message>
    <message>
        <source>Redo %1</source>
        <translation>Rétablir %1</translation>
    </message>
    <message>
        <source>The real Khepera runs the edited network: switch to Simulated to watch %1</source>
        <translation>Le Khepera réel exécute le réseau édité : passez en mode simulé pour regarder %1</translation>
    </message>
    <message>
        <source>Watching %1: the simulated robot runs it (Pause stops it; an edit of the network, or Show Edited Network, returns to the edited one)</source>
        <translation>%1 regardé : le robot simulé l&apos;exécute (Pause l&apos;arrête ; une modification du réseau, ou Afficher le réseau édité, revient au réseau édité)</translation>
    </message>
    <message>
        <source>%1 loaded into the editor</source>
        <translation>%1 chargé dans l&apos;éditeur</translation>
    </message>
    <message>
        <source>Robot &amp;Body</source>
        <translation>&amp;Corps du robot</translation>
    </message>
    <message>
        <source>&amp;Khepera (55 mm, the paper&apos;s robot)</source>
        <translation>&amp;Khepera (55 mm, le robot de l’article)</translation>
    </message>
    <message>
        <source>&amp;e-puck (74 mm, sensors mapped to the Khepera&apos;s)</source>
        <translation>&amp;e-puck (74 mm, capteurs ramenés à ceux du Khepera)</translation>
    </message>
    <message>
        <source>Si&amp;mulated Robot</source>
        <translation>Robot si&amp;mulé</translation>
    </message>
    <message>
        <source>Re&amp;al Robot</source>
        <translation>Robot ré&amp;el</translation>
    </message>
    <message>
        <source>Real e-puck not connected: %1</source>
        <translation>e-puck réel non connecté : %1</translation>
    </message>
    <message>
        <source>Simulated e-puck</source>
        <translation>e-puck simulé</translation>
    </message>
    <message>
        <source>Real e-puck: connected, %1 Hz, %2</source>
        <translation>e-puck réel : connecté, %1 Hz, %2</translation>
    </message>
    <message>
        <source>Real e-puck: connected, %1</source>
        <translation>e-puck réel : connecté, %1</translation>
    </message>
    <message>
        <source>Real e-puck: connecting to %1…</source>
        <translation>e-puck réel : connexion à %1…</translation>
    </message>
    <message>
        <source>Real e-puck: disconnected</source>
        <translation>e-puck réel : déconnecté</translation>
    </message>
    <message>
        <source>Real e-puck: disconnected; error: %1</source>
        <translation>e-puck réel : déconnecté ; erreur : %1</translation>
    </message>
</context>
<context>
    <name>arbib::MichelWorld</name>
    <message>
        <source>line %1: %2</source>
        <translation>ligne %1 : %2</translation>
    </message>
    <message>
        <source>unexpected end of file, expected %1</source>
        <translation>fin de fichier inattendue, attendu : %1</translation>
    </message>
    <message>
        <source>expected &apos;,&apos; after %1</source>
        <translation>&apos;,&apos; attendue après %1</translation>
    </message>
    <message>
        <source>expected an integer %1, found &quot;%2&quot;</source>
        <translation>entier attendu pour %1, trouvé &quot;%2&quot;</translation>
    </message>
    <message>
        <source>expected a number %1, found &quot;%2&quot;</source>
        <translation>nombre attendu pour %1, trouvé &quot;%2&quot;</translation>
    </message>
    <message>
        <source>the header line &quot;obj,type&quot;</source>
        <translation>la ligne d’en-tête &quot;obj,type&quot;</translation>
    </message>
    <message>
        <source>expected the header &quot;obj,type&quot; (two integers)</source>
        <translation>l’en-tête &quot;obj,type&quot; (deux entiers) est attendu</translation>
    </message>
    <message>
        <source>obj flag</source>
        <translation>l’indicateur obj</translation>
    </message>
    <message>
        <source>selected object type</source>
        <translation>le type d’objet sélectionné</translation>
    </message>
    <message>
        <source>obj flag must be 0 or 1</source>
        <translation>l’indicateur obj doit valoir 0 ou 1</translation>
    </message>
    <message>
        <source>an object type name</source>
        <translation>un nom de type d’objet</translation>
    </message>
    <message>
        <source>expected the object type name &quot;%1&quot; (KSim names its types brick, lamp, cork, in this order), found &quot;%2&quot;</source>
        <translation>nom de type d’objet &quot;%1&quot; attendu (KSim nomme ses types brick, lamp, cork, dans cet ordre), trouvé &quot;%2&quot;</translation>
    </message>
    <message>
        <source>an object type angle</source>
        <translation>un angle de type d’objet</translation>
    </message>
    <message>
        <source>object type angle</source>
        <translation>l’angle du type d’objet</translation>
    </message>
    <message>
        <source>a bitmap word</source>
        <translation>un mot du bitmap</translation>
    </message>
    <message>
        <source>bitmap word %1 of 8000: expected up to 16 hex digits, found &quot;%2&quot;</source>
        <translation>mot %1 sur 8000 du bitmap : jusqu’à 16 chiffres hexadécimaux attendus, trouvé &quot;%2&quot;</translation>
    </message>
    <message>
        <source>unexpected content after the bitmap (obj flag is 0)</source>
        <translation>contenu inattendu après le bitmap (l’indicateur obj vaut 0)</translation>
    </message>
    <message>
        <source>unexpected end of file, expected an object line</source>
        <translation>fin de fichier inattendue, une ligne d’objet est attendue</translation>
    </message>
    <message>
        <source>an object line</source>
        <translation>une ligne d’objet</translation>
    </message>
    <message>
        <source>expected an object line &quot;type,x,y,alpha,hasNext&quot;, found &quot;%1&quot;</source>
        <translation>ligne d’objet &quot;type,x,y,alpha,hasNext&quot; attendue, trouvé &quot;%1&quot;</translation>
    </message>
    <message>
        <source>object type</source>
        <translation>le type d’objet</translation>
    </message>
    <message>
        <source>object type %1 is not 0 (brick), 1 (lamp on), 2 (cork) or 3 (lamp off)</source>
        <translation>le type d’objet %1 n’est ni 0 (brique), ni 1 (lampe allumée), ni 2 (bouchon), ni 3 (lampe éteinte)</translation>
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
        <translation>alpha (degrés)</translation>
    </message>
    <message>
        <source>hasNext flag</source>
        <translation>l’indicateur hasNext</translation>
    </message>
    <message>
        <source>hasNext must be 0 or 1</source>
        <translation>hasNext doit valoir 0 ou 1</translation>
    </message>
    <message>
        <source>%1 at (%2, %3) mm is not inside the 1000 x 1000 mm world</source>
        <translation>%1 en (%2, %3) mm n’est pas dans le monde de 1000 x 1000 mm</translation>
    </message>
    <message>
        <source>unexpected content after the last object (hasNext = 0)</source>
        <translation>contenu inattendu après le dernier objet (hasNext = 0)</translation>
    </message>
    <message>
        <source>%1 objects (%2 rectangles of set bitmap pixels, %3 object lines), more than the limit of %4</source>
        <translation>%1 objets (%2 rectangles de pixels allumés du bitmap, %3 lignes d’objet), plus que la limite de %4</translation>
    </message>
</context>
<context>
    <name>arbib::Network</name>
    <message>
        <source>%1 neurons, more than the limit of %2</source>
        <translation>%1 neurones, plus que la limite de %2</translation>
    </message>
    <message>
        <source>%1 synapses, more than the limit of %2</source>
        <translation>%1 synapses, plus que la limite de %2</translation>
    </message>
    <message>
        <source>neuron %1: id out of range</source>
        <translation>neurone %1 : identifiant hors limites</translation>
    </message>
    <message>
        <source>neuron %1: duplicate id</source>
        <translation>neurone %1 : identifiant en double</translation>
    </message>
    <message>
        <source>neuron %1: potential not finite or beyond +-%2 mV</source>
        <translation>neurone %1 : potentiel non fini ou au-delà de ±%2 mV</translation>
    </message>
    <message>
        <source>neuron %1: threshold must be above the reset potential</source>
        <translation>neurone %1 : le seuil doit être supérieur au potentiel de réinitialisation</translation>
    </message>
    <message>
        <source>neuron %1: tau_m must be in (0, %2] ms</source>
        <translation>neurone %1 : tau_m doit être dans ]0, %2] ms</translation>
    </message>
    <message>
        <source>neuron %1: t_ref must be in [0, %2] ms</source>
        <translation>neurone %1 : t_ref doit être dans [0, %2] ms</translation>
    </message>
    <message>
        <source>neuron %1: sensor gain must be in [0, %2] mV</source>
        <translation>neurone %1 : le gain du capteur doit être dans [0, %2] mV</translation>
    </message>
    <message>
        <source>neuron %1: sensor position must be 0..7</source>
        <translation>neurone %1 : la position du capteur doit être entre 0 et 7</translation>
    </message>
    <message>
        <source>neuron %1: a bump sensory neuron has sensor position 0</source>
        <translation>neurone %1 : un neurone sensoriel de contact a la position de capteur 0</translation>
    </message>
    <message>
        <source>neuron %1: diagram position not finite</source>
        <translation>neurone %1 : position dans le diagramme non finie</translation>
    </message>
    <message>
        <source>synapse %1: id out of range</source>
        <translation>synapse %1 : identifiant hors limites</translation>
    </message>
    <message>
        <source>synapse %1: presynaptic neuron %2 does not exist</source>
        <translation>synapse %1 : le neurone présynaptique %2 n’existe pas</translation>
    </message>
    <message>
        <source>synapse %1: targets both a neuron and a synapse</source>
        <translation>synapse %1 : vise à la fois un neurone et une synapse</translation>
    </message>
    <message>
        <source>synapse %1: target synapse %2 does not precede it</source>
        <translation>synapse %1 : la synapse cible %2 ne la précède pas</translation>
    </message>
    <message>
        <source>synapse %1: postsynaptic neuron %2 does not exist</source>
        <translation>synapse %1 : le neurone postsynaptique %2 n’existe pas</translation>
    </message>
    <message>
        <source>synapse %1: duplicate id</source>
        <translation>synapse %1 : identifiant en double</translation>
    </message>
    <message>
        <source>synapse %1: weight not finite or beyond +-%2 mV</source>
        <translation>synapse %1 : poids non fini ou au-delà de ±%2 mV</translation>
    </message>
    <message>
        <source>synapse %1: delay must be 1..%2 steps</source>
        <translation>synapse %1 : le délai doit être de 1 à %2 pas</translation>
    </message>
    <message>
        <source>synapse %1: a facilitatory synapse cannot be plastic</source>
        <translation>synapse %1 : une synapse facilitatrice ne peut pas être plastique</translation>
    </message>
    <message>
        <source>synapse %1: habituation must be in [0, 1]</source>
        <translation>synapse %1 : l’habituation doit être dans [0, 1]</translation>
    </message>
    <message>
        <source>recovery</source>
        <translation>de récupération</translation>
    </message>
    <message>
        <source>associative tau</source>
        <translation>associative</translation>
    </message>
    <message>
        <source>synapse %1: %2 time constant must be in (0, %3] ms</source>
        <translation>synapse %1 : la constante de temps %2 doit être dans ]0, %3] ms</translation>
    </message>
    <message>
        <source>synapse %1: pairing window must be in [0, %2] ms</source>
        <translation>synapse %1 : la fenêtre d’appariement doit être dans [0, %2] ms</translation>
    </message>
    <message>
        <source>synapse %1: associative gain must be in [0, %2]</source>
        <translation>synapse %1 : le gain associatif doit être dans [0, %2]</translation>
    </message>
    <message>
        <source>synapse %1: baseline %2 mV must lie within the efficacy bounds [%3, %4] mV (each within +-%5 mV)</source>
        <translation>synapse %1 : la valeur de base %2 mV doit être comprise dans les bornes d’efficacité [%3, %4] mV (chacune dans ±%5 mV)</translation>
    </message>
    <message>
        <source>synapse %1: target synapse %2 is itself facilitatory (facilitation of a facilitatory synapse is not supported)</source>
        <translation>synapse %1 : la synapse cible %2 est elle-même facilitatrice (la facilitation d’une synapse facilitatrice n’est pas prise en charge)</translation>
    </message>
    <message>
        <source>synapse %1: target synapse %2 is not plastic</source>
        <translation>synapse %1 : la synapse cible %2 n’est pas plastique</translation>
    </message>
    <message>
        <source>synapse %1: a facilitatory weight must be &gt;= 0 mV</source>
        <translation>synapse %1 : un poids facilitateur doit être &gt;= 0 mV</translation>
    </message>
    <message>
        <source>motor trace tau must be in (0, %1] ms</source>
        <translation>le tau de la trace motrice doit être dans ]0, %1] ms</translation>
    </message>
    <message>
        <source>motor gain must be in [0, %1]</source>
        <translation>le gain moteur doit être dans [0, %1]</translation>
    </message>
    <message>
        <source>next neuron id %1 must be above the largest neuron id %2</source>
        <translation>le prochain identifiant de neurone %1 doit être supérieur au plus grand identifiant de neurone %2</translation>
    </message>
    <message>
        <source>next synapse id %1 must be above the largest synapse id %2</source>
        <translation>le prochain identifiant de synapse %1 doit être supérieur au plus grand identifiant de synapse %2</translation>
    </message>
</context>
<context>
    <name>arbib::NetworkCommands</name>
    <message>
        <source>Add %1 neuron</source>
        <translation>Ajouter un neurone %1</translation>
    </message>
    <message>
        <source>Connect %1 to %2</source>
        <translation>Relier %1 à %2</translation>
    </message>
    <message>
        <source>Delete synapse %1</source>
        <translation>Supprimer la synapse %1</translation>
    </message>
    <message>
        <source>Delete neuron %1</source>
        <translation>Supprimer le neurone %1</translation>
    </message>
    <message>
        <source>Delete %1 items</source>
        <translation>Supprimer %1 éléments</translation>
    </message>
    <message>
        <source>Edit neuron %1</source>
        <translation>Modifier le neurone %1</translation>
    </message>
    <message>
        <source>Edit synapse %1</source>
        <translation>Modifier la synapse %1</translation>
    </message>
    <message>
        <source>Move neuron %1</source>
        <translation>Déplacer le neurone %1</translation>
    </message>
    <message>
        <source>Move neurons</source>
        <translation>Déplacer les neurones</translation>
    </message>
    <message>
        <source>Facilitate synapse %1 from neuron %2 (making it plastic)</source>
        <translation>Faciliter la synapse %1 depuis le neurone %2 (la rendre plastique)</translation>
    </message>
    <message>
        <source>Facilitate synapse %1 from neuron %2</source>
        <translation>Faciliter la synapse %1 depuis le neurone %2</translation>
    </message>
</context>
<context>
    <name>arbib::NetworkEditor</name>
    <message>
        <source>Network</source>
        <translation>Réseau</translation>
    </message>
    <message>
        <source>Add Neuron</source>
        <translation>Ajouter un neurone</translation>
    </message>
    <message>
        <source>IR sensory neuron, direct</source>
        <translation>Neurone sensoriel IR, direct</translation>
    </message>
    <message>
        <source>IR sensory neuron, inverse</source>
        <translation>Neurone sensoriel IR, inverse</translation>
    </message>
    <message>
        <source>Light sensory neuron, direct</source>
        <translation>Neurone sensoriel de lumière, direct</translation>
    </message>
    <message>
        <source>Light sensory neuron, inverse</source>
        <translation>Neurone sensoriel de lumière, inverse</translation>
    </message>
    <message>
        <source>Interneuron</source>
        <translation>Interneurone</translation>
    </message>
    <message>
        <source>Reflex interneuron</source>
        <translation>Interneurone réflexe</translation>
    </message>
    <message>
        <source>Motor neuron, left forward</source>
        <translation>Neurone moteur, gauche avant</translation>
    </message>
    <message>
        <source>Motor neuron, left reverse</source>
        <translation>Neurone moteur, gauche arrière</translation>
    </message>
    <message>
        <source>Motor neuron, right forward</source>
        <translation>Neurone moteur, droite avant</translation>
    </message>
    <message>
        <source>Motor neuron, right reverse</source>
        <translation>Neurone moteur, droite arrière</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Relier</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Supprimer</translation>
    </message>
    <message>
        <source>Auto Layout</source>
        <translation>Disposition auto</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Ajuster</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Exporter…</translation>
    </message>
    <message>
        <source>Save the diagram as a PNG or SVG picture</source>
        <translation>Enregistrer le diagramme en image PNG ou SVG</translation>
    </message>
    <message>
        <source>&amp;New Network</source>
        <translation>&amp;Nouveau réseau</translation>
    </message>
    <message>
        <source>&amp;Save Network</source>
        <translation>&amp;Enregistrer le réseau</translation>
    </message>
    <message>
        <source>Save Network &amp;As…</source>
        <translation>Enregistrer le réseau &amp;sous…</translation>
    </message>
    <message>
        <source>Cannot save the network</source>
        <translation>Impossible d’enregistrer le réseau</translation>
    </message>
    <message>
        <source>Save Network</source>
        <translation>Enregistrer le réseau</translation>
    </message>
    <message>
        <source>ARBIB networks (*.json)</source>
        <translation>Réseaux ARBIB (*.json)</translation>
    </message>
    <message>
        <source>Export Diagram</source>
        <translation>Exporter le diagramme</translation>
    </message>
    <message>
        <source>SVG pictures (*.svg);;PNG pictures (*.png)</source>
        <translation>Images SVG (*.svg);;Images PNG (*.png)</translation>
    </message>
    <message>
        <source>Cannot export the diagram</source>
        <translation>Impossible d’exporter le diagramme</translation>
    </message>
    <message>
        <source>Bump sensory neuron (contact)</source>
        <translation>Neurone sensoriel de choc (contact)</translation>
    </message>
    <message>
        <source>Drag from one neuron to another to add a synapse, or from a neuron onto a synapse to add a facilitatory synapse (or hold Shift while dragging)</source>
        <translation>Glisser d’un neurone à un autre pour ajouter une synapse, ou d’un neurone sur une synapse pour ajouter une synapse facilitatrice (ou maintenir Maj en glissant)</translation>
    </message>
    <message>
        <source>Load into Editor</source>
        <translation>Charger dans l&apos;éditeur</translation>
    </message>
    <message>
        <source>Replace the edited network with the network shown</source>
        <translation>Remplacer le réseau édité par le réseau affiché</translation>
    </message>
    <message>
        <source>Show Edited Network</source>
        <translation>Afficher le réseau édité</translation>
    </message>
    <message>
        <source>Showing %1: read-only.</source>
        <translation>Affichage de %1 : lecture seule.</translation>
    </message>
    <message>
        <source>The diagram shows the network driving the robot, which is read-only: show the edited network to edit it.</source>
        <translation>Le diagramme montre le réseau qui conduit le robot, en lecture seule : affichez le réseau édité pour le modifier.</translation>
    </message>
    <message>
        <source>Sensors on top, interneurons in layers by their path from the sensors, motors below</source>
        <translation>Capteurs en haut, interneurones en couches selon leur chemin depuis les capteurs, moteurs en bas</translation>
    </message>
    <message>
        <source>Zoom In</source>
        <translation>Zoom avant</translation>
    </message>
    <message>
        <source>Zoom in (or Ctrl+wheel over the diagram)</source>
        <translation>Zoom avant (ou Ctrl+molette sur le diagramme)</translation>
    </message>
    <message>
        <source>Zoom Out</source>
        <translation>Zoom arrière</translation>
    </message>
    <message>
        <source>Zoom out (or Ctrl+wheel over the diagram)</source>
        <translation>Zoom arrière (ou Ctrl+molette sur le diagramme)</translation>
    </message>
    <message>
        <source>Show the whole network (Ctrl+wheel over the diagram zooms)</source>
        <translation>Afficher tout le réseau (Ctrl+molette sur le diagramme zoome)</translation>
    </message>
</context>
<context>
    <name>arbib::NetworkJson</name>
    <message>
        <source>unknown value &quot;%1&quot;, expected one of: %2</source>
        <translation>valeur inconnue &quot;%1&quot;, valeurs possibles : %2</translation>
    </message>
    <message>
        <source>unknown key</source>
        <translation>clé inconnue</translation>
    </message>
    <message>
        <source>must be above 0 ms</source>
        <translation>doit être supérieur à 0 ms</translation>
    </message>
    <message>
        <source>threshold %1 mV must be above the reset potential %2 mV</source>
        <translation>le seuil %1 mV doit être supérieur au potentiel de réinitialisation %2 mV</translation>
    </message>
    <message>
        <source>only sensory neurons have a sensor</source>
        <translation>seuls les neurones sensoriels ont un capteur</translation>
    </message>
    <message>
        <source>only motor neurons have a motor role</source>
        <translation>seuls les neurones moteurs ont un rôle moteur</translation>
    </message>
    <message>
        <source>lower bound %1 mV is above the baseline weight_mv %2 mV</source>
        <translation>la borne inférieure %1 mV est au-dessus de la valeur de base weight_mv %2 mV</translation>
    </message>
    <message>
        <source>upper bound %1 mV is below the baseline weight_mv %2 mV</source>
        <translation>la borne supérieure %1 mV est au-dessous de la valeur de base weight_mv %2 mV</translation>
    </message>
    <message>
        <source>synapse %1 is itself facilitatory; facilitation of a facilitatory synapse is not supported</source>
        <translation>la synapse %1 est elle-même facilitatrice ; la facilitation d’une synapse facilitatrice n’est pas prise en charge</translation>
    </message>
    <message>
        <source>synapse %1 is not plastic (give it a &quot;plastic&quot; object)</source>
        <translation>la synapse %1 n’est pas plastique (donnez-lui un objet &quot;plastic&quot;)</translation>
    </message>
    <message>
        <source>a facilitatory weight must be &gt;= 0 mV, found %1</source>
        <translation>un poids facilitateur doit être &gt;= 0 mV, trouvé %1</translation>
    </message>
    <message>
        <source>duplicate neuron id %1</source>
        <translation>identifiant de neurone %1 en double</translation>
    </message>
    <message>
        <source>plastic synapses need &quot;version&quot;: 2</source>
        <translation>les synapses plastiques exigent &quot;version&quot;: 2</translation>
    </message>
    <message>
        <source>duplicate synapse id %1</source>
        <translation>identifiant de synapse %1 en double</translation>
    </message>
    <message>
        <source>presynaptic neuron %1 does not exist</source>
        <translation>le neurone présynaptique %1 n’existe pas</translation>
    </message>
    <message>
        <source>needs exactly one of &quot;post&quot; (a neuron) and &quot;post_synapse&quot; (a synapse)</source>
        <translation>il faut exactement l’un de &quot;post&quot; (un neurone) et &quot;post_synapse&quot; (une synapse)</translation>
    </message>
    <message>
        <source>postsynaptic neuron %1 does not exist</source>
        <translation>le neurone postsynaptique %1 n’existe pas</translation>
    </message>
    <message>
        <source>synapse %1 is not listed before this one</source>
        <translation>la synapse %1 n’est pas listée avant celle-ci</translation>
    </message>
    <message>
        <source>a facilitatory synapse (post_synapse) cannot be plastic</source>
        <translation>une synapse facilitatrice (post_synapse) ne peut pas être plastique</translation>
    </message>
    <message>
        <source>not saved, the network is invalid: %1</source>
        <translation>non enregistré, le réseau est invalide : %1</translation>
    </message>
</context>
<context>
    <name>arbib::NeuronItem</name>
    <message>
        <source>Neuron %1 (%2)</source>
        <translation>Neurone %1 (%2)</translation>
    </message>
    <message>
        <source>, %1 sensor %2, %3 mode</source>
        <translation>, capteur %1 %2, mode %3</translation>
    </message>
    <message>
        <source>direct</source>
        <translation>direct</translation>
    </message>
    <message>
        <source>inverse</source>
        <translation>inverse</translation>
    </message>
</context>
<context>
    <name>arbib::OdometryOverlay</name>
    <message>
        <source>real robot, estimated (odometry)</source>
        <translation>robot réel, estimé (odométrie)</translation>
    </message>
</context>
<context>
    <name>arbib::PlacementView</name>
    <message>
        <source>wall</source>
        <translation>mur</translation>
    </message>
    <message>
        <source>open space: nothing within 20 cm, no lamp near</source>
        <translation>espace libre : rien à moins de 20 cm, aucune lampe proche</translation>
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
        <translation>Sensoriel</translation>
    </message>
    <message>
        <source>Interneuron</source>
        <translation>Interneurone</translation>
    </message>
    <message>
        <source>Reflex interneuron</source>
        <translation>Interneurone réflexe</translation>
    </message>
    <message>
        <source>Motor</source>
        <translation>Moteur</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Type</translation>
    </message>
    <message>
        <source>IR proximity</source>
        <translation>Proximité IR</translation>
    </message>
    <message>
        <source>Ambient light</source>
        <translation>Lumière ambiante</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Capteur</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <source>Direct</source>
        <translation>Direct</translation>
    </message>
    <message>
        <source>Inverse</source>
        <translation>Inverse</translation>
    </message>
    <message>
        <source>Direct: fires in proportion to the stimulus; inverse: to its absence</source>
        <translation>Direct : décharge en proportion du stimulus ; inverse : de son absence</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Mode</translation>
    </message>
    <message>
        <source> mV</source>
        <translation> mV</translation>
    </message>
    <message>
        <source>Depolarisation at full stimulus (V∞ − E_L)</source>
        <translation>Dépolarisation à stimulus maximal (V∞ − E_L)</translation>
    </message>
    <message>
        <source>Sensor gain</source>
        <translation>Gain du capteur</translation>
    </message>
    <message>
        <source>Left forward</source>
        <translation>Gauche avant</translation>
    </message>
    <message>
        <source>Left reverse</source>
        <translation>Gauche arrière</translation>
    </message>
    <message>
        <source>Right forward</source>
        <translation>Droite avant</translation>
    </message>
    <message>
        <source>Right reverse</source>
        <translation>Droite arrière</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>Resting E_L</source>
        <translation>Repos E_L</translation>
    </message>
    <message>
        <source>Threshold V_th</source>
        <translation>Seuil V_th</translation>
    </message>
    <message>
        <source>Reset V_reset</source>
        <translation>Réinitialisation V_reset</translation>
    </message>
    <message>
        <source>Time constant τ_m</source>
        <translation>Constante de temps τ_m</translation>
    </message>
    <message>
        <source>Refractory t_ref</source>
        <translation>Période réfractaire t_ref</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>Étiquette</translation>
    </message>
    <message>
        <source>Positive: excitatory; negative: inhibitory</source>
        <translation>Positif : excitatrice ; négatif : inhibitrice</translation>
    </message>
    <message>
        <source> step(s)</source>
        <translation> pas</translation>
    </message>
    <message>
        <source>Weight</source>
        <translation>Poids</translation>
    </message>
    <message>
        <source>Delay</source>
        <translation>Délai</translation>
    </message>
    <message>
        <source>Neuron %1</source>
        <translation>Neurone %1</translation>
    </message>
    <message>
        <source>Synapse %1: neuron %2 → neuron %3</source>
        <translation>Synapse %1 : neurone %2 → neurone %3</translation>
    </message>
    <message>
        <source>Select a neuron or a synapse to edit it.

Drag a neuron to move it; Shift+drag from one neuron to another (or use Connect) to add a synapse, from a neuron onto a synapse to add a facilitatory synapse.</source>
        <translation>Sélectionnez un neurone ou une synapse pour le modifier.

Glissez un neurone pour le déplacer ; Maj+glisser d’un neurone à un autre (ou « Relier ») ajoute une synapse, d’un neurone sur une synapse une synapse facilitatrice.</translation>
    </message>
    <message>
        <source>Bump (contact)</source>
        <translation>Choc (contact)</translation>
    </message>
    <message>
        <source>Plastic (learns)</source>
        <translation>Plastique (apprend)</translation>
    </message>
    <message>
        <source>Habituates with use, is raised by facilitatory synapses (sensitisation) and more so when paired with its own activity (conditioning); the weight is then its baseline</source>
        <translation>S’habitue à l’usage, est renforcée par les synapses facilitatrices (sensibilisation), davantage encore quand elles suivent sa propre activité (conditionnement) ; le poids est alors sa valeur de base</translation>
    </message>
    <message>
        <source>Habituation k_h</source>
        <translation>Habituation k_h</translation>
    </message>
    <message>
        <source>Recovery τ_r</source>
        <translation>Récupération τ_r</translation>
    </message>
    <message>
        <source>Pairing window</source>
        <translation>Fenêtre d’appariement</translation>
    </message>
    <message>
        <source>Associative gain k_a</source>
        <translation>Gain associatif k_a</translation>
    </message>
    <message>
        <source>Associative τ_a</source>
        <translation>τ_a associatif</translation>
    </message>
    <message>
        <source>Efficacy min</source>
        <translation>Efficacité min</translation>
    </message>
    <message>
        <source>Efficacy max</source>
        <translation>Efficacité max</translation>
    </message>
    <message>
        <source>Fraction of (efficacy − min) that each transmitted spike removes (habituation)</source>
        <translation>Fraction de (efficacité − min) que retire chaque impulsion transmise (habituation)</translation>
    </message>
    <message>
        <source>Time constant of the short-term efficacy back to the baseline</source>
        <translation>Constante de temps du retour de l’efficacité à court terme vers la valeur de base</translation>
    </message>
    <message>
        <source>A facilitatory spike is paired when this synapse&apos;s presynaptic neuron fired at most this long before</source>
        <translation>Une impulsion facilitatrice est appariée quand le neurone présynaptique de cette synapse a émis au plus ce temps auparavant</translation>
    </message>
    <message>
        <source>A paired facilitatory spike adds this times its facilitation to the associative part</source>
        <translation>Une impulsion facilitatrice appariée ajoute ce facteur fois sa facilitation à la part associative</translation>
    </message>
    <message>
        <source>Time constant of the associative (conditioned) part back to 0</source>
        <translation>Constante de temps du retour à 0 de la part associative (conditionnée)</translation>
    </message>
    <message>
        <source>Lower efficacy bound (at most the baseline)</source>
        <translation>Borne inférieure de l’efficacité (au plus la valeur de base)</translation>
    </message>
    <message>
        <source>Upper efficacy bound (at least the baseline)</source>
        <translation>Borne supérieure de l’efficacité (au moins la valeur de base)</translation>
    </message>
    <message>
        <source>Facilitatory synapse %1: neuron %2 → synapse %3</source>
        <translation>Synapse facilitatrice %1 : neurone %2 → synapse %3</translation>
    </message>
    <message>
        <source>Facilitation</source>
        <translation>Facilitation</translation>
    </message>
    <message>
        <source>Added to the target&apos;s efficacy by each spike</source>
        <translation>Ajoutée à l’efficacité de la cible à chaque impulsion</translation>
    </message>
    <message>
        <source>Baseline w0</source>
        <translation>Valeur de base w0</translation>
    </message>
    <message>
        <source>Facilitated by synapse(s) %1</source>
        <translation>Facilitée par la ou les synapses %1</translation>
    </message>
    <message>
        <source>Synapse %1 stays plastic: facilitatory synapse(s) %2 act on it. Delete them first.</source>
        <translation>La synapse %1 reste plastique : la ou les synapses facilitatrices %2 agissent sur elle. Supprimez-les d’abord.</translation>
    </message>
    <message>
        <source>Edit refused: %1</source>
        <translation>Modification refusée : %1</translation>
    </message>
</context>
<context>
    <name>arbib::Protocol</name>
    <message>
        <source>no error</source>
        <translation>aucune erreur</translation>
    </message>
    <message>
        <source>garbage</source>
        <translation>données illisibles</translation>
    </message>
    <message>
        <source>wrong reply</source>
        <translation>mauvaise réponse</translation>
    </message>
    <message>
        <source>wrong number of values</source>
        <translation>mauvais nombre de valeurs</translation>
    </message>
    <message>
        <source>value out of range</source>
        <translation>valeur hors limites</translation>
    </message>
    <message>
        <source>%1 to %2: %3 (got %4)</source>
        <translation>%1 à %2 : %3 (reçu %4)</translation>
    </message>
    <message>
        <source>empty line</source>
        <translation>ligne vide</translation>
    </message>
    <message>
        <source>control bytes in the reply</source>
        <translation>octets de contrôle dans la réponse</translation>
    </message>
    <message>
        <source>a reply starts with a letter</source>
        <translation>une réponse commence par une lettre</translation>
    </message>
    <message>
        <source>expected &apos;,&apos; after the letter</source>
        <translation>&apos;,&apos; attendue après la lettre</translation>
    </message>
    <message>
        <source>expected a reply starting &apos;%1&apos;</source>
        <translation>une réponse commençant par &apos;%1&apos; est attendue</translation>
    </message>
    <message>
        <source>expected %1 value(s)</source>
        <translation>%1 valeur(s) attendue(s)</translation>
    </message>
    <message>
        <source>empty version field</source>
        <translation>champ de version vide</translation>
    </message>
    <message>
        <source>value %1 is not an integer</source>
        <translation>la valeur %1 n’est pas un entier</translation>
    </message>
    <message>
        <source>value %1 = %2 outside %3..%4</source>
        <translation>la valeur %1 = %2 est hors de %3..%4</translation>
    </message>
</context>
<context>
    <name>arbib::Reproduction</name>
    <message>
        <source>already exists and is not empty; use --resume to continue the experiment in it or --force to replace it</source>
        <translation>existe déjà et n’est pas vide ; utilisez --resume pour y poursuivre l’expérience ou --force pour la remplacer</translation>
    </message>
    <message>
        <source>cannot remove the earlier results</source>
        <translation>impossible de supprimer les résultats précédents</translation>
    </message>
    <message>
        <source>line %1: expected a header with generation, best and mean</source>
        <translation>ligne %1 : un en-tête avec generation, best et mean est attendu</translation>
    </message>
    <message>
        <source>line %1: expected numbers in the generation, best and mean columns</source>
        <translation>ligne %1 : des nombres sont attendus dans les colonnes generation, best et mean</translation>
    </message>
    <message>
        <source>cannot create the directory</source>
        <translation>impossible de créer le dossier</translation>
    </message>
    <message>
        <source>test steps</source>
        <translation>pas de test</translation>
    </message>
    <message>
        <source>must be at least 1</source>
        <translation>doit valoir au moins 1</translation>
    </message>
    <message>
        <source>already exists and is not empty; use --resume to continue the reproduction in it or --force to replace it</source>
        <translation>existe déjà et n’est pas vide ; utilisez --resume pour y poursuivre la reproduction ou --force pour la remplacer</translation>
    </message>
    <message>
        <source>run %1 has finished %2 of %3 generations; run it (arbib reproduce --run %1 --resume) before collecting</source>
        <translation>l’essai %1 a terminé %2 générations sur %3 ; lancez-le (arbib reproduce --run %1 --resume) avant de collecter</translation>
    </message>
    <message>
        <source>the run was tested for %1 steps; collect with --test-steps %1 (or run the tasks again)</source>
        <translation>l’essai a été testé sur %1 pas ; collectez avec --test-steps %1 (ou relancez les tâches)</translation>
    </message>
</context>
<context>
    <name>arbib::RobotLink</name>
    <message>
        <source>no error</source>
        <translation>aucune erreur</translation>
    </message>
    <message>
        <source>cannot open</source>
        <translation>ouverture impossible</translation>
    </message>
    <message>
        <source>no reply</source>
        <translation>pas de réponse</translation>
    </message>
    <message>
        <source>garbage</source>
        <translation>données illisibles</translation>
    </message>
    <message>
        <source>wrong reply</source>
        <translation>mauvaise réponse</translation>
    </message>
    <message>
        <source>device lost</source>
        <translation>périphérique perdu</translation>
    </message>
    <message>
        <source>busy</source>
        <translation>occupé</translation>
    </message>
    <message>
        <source>not open</source>
        <translation>non ouvert</translation>
    </message>
</context>
<context>
    <name>arbib::RobotMapping</name>
    <message>
        <source>expected 8 curves, one per sensor</source>
        <translation>8 courbes sont attendues, une par capteur</translation>
    </message>
    <message>
        <source>expected an array of [raw, model] points</source>
        <translation>un tableau de points [raw, model] est attendu</translation>
    </message>
    <message>
        <source>expected [raw, model]</source>
        <translation>[raw, model] attendu</translation>
    </message>
</context>
<context>
    <name>arbib::RobotPanel</name>
    <message>
        <source>left 90°</source>
        <translation>gauche 90°</translation>
    </message>
    <message>
        <source>left 45°</source>
        <translation>gauche 45°</translation>
    </message>
    <message>
        <source>left 10°</source>
        <translation>gauche 10°</translation>
    </message>
    <message>
        <source>right 10°</source>
        <translation>droite 10°</translation>
    </message>
    <message>
        <source>right 45°</source>
        <translation>droite 45°</translation>
    </message>
    <message>
        <source>right 90°</source>
        <translation>droite 90°</translation>
    </message>
    <message>
        <source>back right</source>
        <translation>arrière droite</translation>
    </message>
    <message>
        <source>back left</source>
        <translation>arrière gauche</translation>
    </message>
    <message>
        <source>IR proximity</source>
        <translation>Proximité IR</translation>
    </message>
    <message>
        <source>Raw IR value, 0 (nothing) to 1023 (touching)</source>
        <translation>Valeur IR brute, de 0 (rien) à 1023 (contact)</translation>
    </message>
    <message>
        <source>Ambient light</source>
        <translation>Lumière ambiante</translation>
    </message>
    <message>
        <source>Raw light value, ~50 (bright) to ~500 (dark); the bar shows brightness</source>
        <translation>Valeur de lumière brute, ~50 (clair) à ~500 (sombre) ; la barre montre la luminosité</translation>
    </message>
    <message>
        <source>Wheel speeds (mm/s)</source>
        <translation>Vitesses des roues (mm/s)</translation>
    </message>
    <message>
        <source>left</source>
        <translation>gauche</translation>
    </message>
    <message>
        <source>right</source>
        <translation>droite</translation>
    </message>
    <message>
        <source>x %1 mm, y %2 mm, heading %3°</source>
        <translation>x %1 mm, y %2 mm, cap %3°</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <source>Simulated</source>
        <translation>Simulé</translation>
    </message>
    <message>
        <source>The simulated Khepera in the arena drives the plots and values</source>
        <translation>Le Khepera simulé de l&apos;arène alimente les courbes et les valeurs</translation>
    </message>
    <message>
        <source>The network drives a real Khepera over its serial link</source>
        <translation>Le réseau pilote un Khepera réel par sa liaison série</translation>
    </message>
    <message>
        <source>Connection…</source>
        <translation>Connexion…</translation>
    </message>
    <message>
        <source>Serial port and baud rate of the real Khepera</source>
        <translation>Port série et débit du Khepera réel</translation>
    </message>
    <message>
        <source>The speed command last sent to the real robot, in D units of 8 mm/s</source>
        <translation>La dernière commande de vitesse envoyée au robot réel, en unités D de 8 mm/s</translation>
    </message>
    <message>
        <source>no device chosen</source>
        <translation>aucun périphérique choisi</translation>
    </message>
    <message>
        <source>Connected: %1</source>
        <translation>Connecté : %1</translation>
    </message>
    <message>
        <source>Connected: %1 (%2)</source>
        <translation>Connecté : %1 (%2)</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Connexion à %1…</translation>
    </message>
    <message>
        <source>Disconnected (%1)</source>
        <translation>Déconnecté (%1)</translation>
    </message>
    <message>
        <source>Loop: not running</source>
        <translation>Boucle : arrêtée</translation>
    </message>
    <message>
        <source>Loop: paused (press Start to drive)</source>
        <translation>Boucle : en pause (Démarrer pour piloter)</translation>
    </message>
    <message>
        <source>Loop: running, measuring the rate…</source>
        <translation>Boucle : en marche, mesure de la fréquence…</translation>
    </message>
    <message>
        <source>Loop: %1 Hz</source>
        <translation>Boucle : %1 Hz</translation>
    </message>
    <message>
        <source>Last error: %1</source>
        <translation>Dernière erreur : %1</translation>
    </message>
    <message>
        <source>Command: D,%1,%2</source>
        <translation>Commande : D,%1,%2</translation>
    </message>
    <message>
        <source>Estimated (odometry): x %1 mm, y %2 mm, heading %3°</source>
        <translation>Estimé (odométrie) : x %1 mm, y %2 mm, cap %3°</translation>
    </message>
    <message>
        <source>The simulated robot hit an obstacle in the last step (the contact model&apos;s bump state, as Michel&apos;s simulator shows it)</source>
        <translation>Le robot simulé a heurté un obstacle au dernier pas (l&apos;état de choc du modèle de contact, comme l&apos;affiche le simulateur de Michel)</translation>
    </message>
    <message>
        <source>(Bump)</source>
        <translation>(Choc)</translation>
    </message>
    <message>
        <source>No contact</source>
        <translation>Aucun contact</translation>
    </message>
    <message>
        <source>No reading from the robot</source>
        <translation>Aucune lecture du robot</translation>
    </message>
    <message>
        <source>Commands whose reply did not come even when sent a second time, of all commands sent since connecting; and how many were sent a second time</source>
        <translation>Commandes dont la réponse n&apos;est pas venue même après un second envoi, sur toutes les commandes envoyées depuis la connexion ; et combien ont été envoyées une seconde fois</translation>
    </message>
    <message>
        <source>Lost replies: %1 of %2 (%3 resent)</source>
        <translation>Réponses perdues : %1 sur %2 (%3 renvoyées)</translation>
    </message>
    <message>
        <source>The speed command last sent to the real robot, in e-puck steps/s (0.1288 mm a step)</source>
        <translation>La dernière consigne de vitesse envoyée au robot réel, en pas/s de l’e-puck (0,1288 mm par pas)</translation>
    </message>
    <message>
        <source>Command: D,%1,%2 steps/s</source>
        <translation>Consigne : D,%1,%2 pas/s</translation>
    </message>
    <message>
        <source>Real robot</source>
        <translation>Robot réel</translation>
    </message>
</context>
<context>
    <name>arbib::SerialLink</name>
    <message>
        <source>%1 at %2 baud</source>
        <translation>%1 à %2 bauds</translation>
    </message>
    <message>
        <source>%1 is already open</source>
        <translation>%1 est déjà ouvert</translation>
    </message>
    <message>
        <source>no serial device given</source>
        <translation>aucun port série indiqué</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>impossible d’ouvrir %1 : %2</translation>
    </message>
    <message>
        <source>%1 is not connected</source>
        <translation>%1 n’est pas connecté</translation>
    </message>
    <message>
        <source>a request to %1 is already running</source>
        <translation>une requête vers %1 est déjà en cours</translation>
    </message>
    <message>
        <source>more than %1 bytes without a line end</source>
        <translation>plus de %1 octets sans fin de ligne</translation>
    </message>
    <message>
        <source>garbage from %1 in reply to %2 (%3 attempt(s)): %4; is the baud rate right (%5)?</source>
        <translation>données illisibles de %1 en réponse à %2 (%3 tentative(s)) : %4 ; le débit est-il correct (%5) ?</translation>
    </message>
    <message>
        <source>wrong reply from %1 to %2 (%3 attempt(s)): %4</source>
        <translation>mauvaise réponse de %1 à %2 (%3 tentative(s)) : %4</translation>
    </message>
    <message>
        <source>BIOS %1, protocol %2</source>
        <translation>BIOS %1, protocole %2</translation>
    </message>
    <message>
        <source>%1 went away (%2): unplugged, switched off, or the emulator stopped</source>
        <translation>%1 a disparu (%2) : débranché, éteint, ou l’émulateur s’est arrêté</translation>
    </message>
    <message>
        <source>no reply to %1 from %2: %3 command(s) in a row unanswered, each sent twice with %4 ms to answer; is the robot on, connected and set to %5 baud?</source>
        <translation>pas de réponse à %1 de %2 : %3 commande(s) de suite sans réponse, chacune envoyée deux fois avec %4 ms pour répondre ; le robot est-il allumé, connecté et réglé sur %5 bauds ?</translation>
    </message>
    <message>
        <source>e-puck on %1 at %2 baud</source>
        <translation>e-puck sur %1 à %2 bauds</translation>
    </message>
    <message>
        <source>%1 baud is not a %2 rate (%3)</source>
        <translation>%1 bauds n’est pas un débit du %2 (%3)</translation>
    </message>
    <message>
        <source>cannot configure %1 (%2 baud, 8N%3): %4</source>
        <translation>impossible de configurer %1 (%2 bauds, 8N%3) : %4</translation>
    </message>
</context>
<context>
    <name>arbib::SimulatedLink</name>
    <message>
        <source>simulated Khepera</source>
        <translation>Khepera simulé</translation>
    </message>
    <message>
        <source>the simulated link is closed</source>
        <translation>la liaison simulée est fermée</translation>
    </message>
    <message>
        <source>a request is already running</source>
        <translation>une requête est déjà en cours</translation>
    </message>
</context>
<context>
    <name>arbib::Stimulus</name>
    <message>
        <source>line %1: header lacks column &apos;%2&apos; (a stimulus needs ir0..ir7 and light0..light7)</source>
        <translation>ligne %1 : l’en-tête n’a pas de colonne &apos;%2&apos; (un stimulus demande ir0..ir7 et light0..light7)</translation>
    </message>
    <message>
        <source>line %1: %2 cells, column &apos;%3&apos; missing</source>
        <translation>ligne %1 : %2 cellules, colonne &apos;%3&apos; manquante</translation>
    </message>
    <message>
        <source>line %1: column &apos;%2&apos; is not a finite number</source>
        <translation>ligne %1 : la colonne &apos;%2&apos; n’est pas un nombre fini</translation>
    </message>
    <message>
        <source>no header line: not a trace or stimulus file</source>
        <translation>pas de ligne d’en-tête : ni une trace ni un fichier de stimulus</translation>
    </message>
    <message>
        <source>the stimulus has no rows</source>
        <translation>le stimulus n’a aucune ligne</translation>
    </message>
</context>
<context>
    <name>arbib::SynapseItem</name>
    <message>
        <source>Synapse %1: %2 → %3, %4 mV, delay %5 step(s)</source>
        <translation>Synapse %1 : %2 → %3, %4 mV, délai %5 pas</translation>
    </message>
    <message>
        <source>Plastic: efficacy within [%1, %2] mV, baseline %3 mV</source>
        <translation>Plastique : efficacité dans [%1, %2] mV, valeur de base %3 mV</translation>
    </message>
    <message>
        <source>Facilitatory synapse %1: neuron %2 → synapse %3, +%4 mV per spike, delay %5 step(s)</source>
        <translation>Synapse facilitatrice %1 : neurone %2 → synapse %3, +%4 mV par impulsion, délai %5 pas</translation>
    </message>
</context>
<context>
    <name>arbib::TraceIO</name>
    <message>
        <source>line %1: header lacks column &apos;%2&apos;</source>
        <translation>ligne %1 : il manque la colonne &apos;%2&apos; dans l’en-tête</translation>
    </message>
    <message>
        <source>line %1: %2 cells, expected at least %3</source>
        <translation>ligne %1 : %2 cellules, au moins %3 attendues</translation>
    </message>
    <message>
        <source>line %1: column &apos;%2&apos; is not a finite number</source>
        <translation>ligne %1 : la colonne &apos;%2&apos; n’est pas un nombre fini</translation>
    </message>
    <message>
        <source>no header line: not a trace file</source>
        <translation>pas de ligne d’en-tête : ce n’est pas un fichier de trace</translation>
    </message>
    <message>
        <source>the trace has no rows</source>
        <translation>la trace n’a aucune ligne</translation>
    </message>
</context>
<context>
    <name>arbib::World</name>
    <message>
        <source>arena size must be positive and finite</source>
        <translation>la taille de l’arène doit être positive et finie</translation>
    </message>
    <message>
        <source>robot start pose is not finite</source>
        <translation>la pose de départ du robot n’est pas finie</translation>
    </message>
    <message>
        <source>robot start pose is outside the arena</source>
        <translation>la pose de départ du robot est hors de l’arène</translation>
    </message>
    <message>
        <source>object %1 (id %2): id must be positive</source>
        <translation>objet %1 (id %2) : l’identifiant doit être positif</translation>
    </message>
    <message>
        <source>object %1 (id %2): duplicate id</source>
        <translation>objet %1 (id %2) : identifiant en double</translation>
    </message>
    <message>
        <source>object %1 (id %2): a coordinate or size is not finite</source>
        <translation>objet %1 (id %2) : une coordonnée ou une taille n’est pas finie</translation>
    </message>
    <message>
        <source>object %1 (id %2): length and width must be positive</source>
        <translation>objet %1 (id %2) : la longueur et la largeur doivent être positives</translation>
    </message>
    <message>
        <source>object %1 (id %2): extends outside the %3 m x %4 m arena</source>
        <translation>objet %1 (id %2) : dépasse de l’arène de %3 m x %4 m</translation>
    </message>
</context>
<context>
    <name>arbib::WorldCommands</name>
    <message>
        <source>Add %1</source>
        <translation>Ajouter %1</translation>
    </message>
    <message>
        <source>Delete object %1</source>
        <translation>Supprimer l’objet %1</translation>
    </message>
    <message>
        <source>Change %1</source>
        <translation>Modifier %1</translation>
    </message>
    <message>
        <source>Move the robot</source>
        <translation>Déplacer le robot</translation>
    </message>
</context>
<context>
    <name>arbib::WorldEditor</name>
    <message>
        <source>&amp;Edit World</source>
        <translation>&amp;Modifier le monde</translation>
    </message>
    <message>
        <source>Edit the world with the mouse: add, move, rotate and delete objects, drag the robot (right button pans)</source>
        <translation>Modifier le monde à la souris : ajouter, déplacer, tourner et supprimer des objets, déplacer le robot (le bouton droit fait défiler)</translation>
    </message>
    <message>
        <source>Select</source>
        <translation>Sélectionner</translation>
    </message>
    <message>
        <source>Wall</source>
        <translation>Mur</translation>
    </message>
    <message>
        <source>Brick</source>
        <translation>Brique</translation>
    </message>
    <message>
        <source>Lamp</source>
        <translation>Lampe</translation>
    </message>
    <message>
        <source>Cork</source>
        <translation>Bouchon</translation>
    </message>
    <message>
        <source>Turn Left 15°</source>
        <translation>Tourner à gauche de 15°</translation>
    </message>
    <message>
        <source>Turn Right 15°</source>
        <translation>Tourner à droite de 15°</translation>
    </message>
    <message>
        <source>Delete Object</source>
        <translation>Supprimer l’objet</translation>
    </message>
    <message>
        <source>Lamp On/Off</source>
        <translation>Lampe allumée/éteinte</translation>
    </message>
</context>
<context>
    <name>arbib::WorldJson</name>
    <message>
        <source>unknown key</source>
        <translation>clé inconnue</translation>
    </message>
    <message>
        <source>give either %1 or %2, not both</source>
        <translation>indiquez %1 ou %2, pas les deux</translation>
    </message>
    <message>
        <source>must be positive</source>
        <translation>doit être positif</translation>
    </message>
    <message>
        <source>duplicate id %1</source>
        <translation>identifiant %1 en double</translation>
    </message>
    <message>
        <source>unknown kind &quot;%1&quot; (expected wall, brick, lamp, cork or rect)</source>
        <translation>type inconnu &quot;%1&quot; (attendu : wall, brick, lamp, cork ou rect)</translation>
    </message>
    <message>
        <source>only lamps have lamp_on</source>
        <translation>seules les lampes ont lamp_on</translation>
    </message>
    <message>
        <source>the object extends outside the %1 m x %2 m arena</source>
        <translation>l’objet dépasse de l’arène de %1 m x %2 m</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>The example network %1 is missing from this build.</source>
        <translation>Le réseau d’exemple %1 manque dans cette version.</translation>
    </message>
    <message>
        <source>Watch a spiking nervous system drive a simulated Khepera robot.</source>
        <translation>Regarder un système nerveux impulsionnel piloter un robot Khepera simulé.</translation>
    </message>
    <message>
        <source>Network file to run instead of the Figure 2 example.</source>
        <translation>Fichier de réseau à exécuter au lieu de l’exemple de la figure 2.</translation>
    </message>
    <message>
        <source>FILE</source>
        <translation>FICHIER</translation>
    </message>
    <message>
        <source>Built-in world name or world file (.json or .world).</source>
        <translation>Nom d’un monde intégré ou fichier de monde (.json ou .world).</translation>
    </message>
    <message>
        <source>NAME|FILE</source>
        <translation>NOM|FICHIER</translation>
    </message>
    <message>
        <source>Open paused instead of running.</source>
        <translation>Ouvrir en pause au lieu de démarrer.</translation>
    </message>
    <message>
        <source>User interface language (en, fr, de).</source>
        <translation>Langue de l’interface (en, fr, de).</translation>
    </message>
    <message>
        <source>CODE</source>
        <translation>CODE</translation>
    </message>
    <message>
        <source>Start an evolution job with this configuration file.</source>
        <translation>Lancer une tâche d’évolution avec ce fichier de configuration.</translation>
    </message>
    <message>
        <source>CONFIG</source>
        <translation>CONFIG</translation>
    </message>
    <message>
        <source>Output directory of the --evolve job (replaced).</source>
        <translation>Répertoire de sortie de la tâche --evolve (remplacé).</translation>
    </message>
    <message>
        <source>DIR</source>
        <translation>RÉP</translation>
    </message>
    <message>
        <source>Evaluation threads of the --evolve job (0 = all).</source>
        <translation>Fils d’évaluation de la tâche --evolve (0 = tous).</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>With --evolve: print generations per second and the event loop&apos;s worst delay, then quit.</source>
        <translation>Avec --evolve : afficher les générations par seconde et le pire retard de la boucle d’événements, puis quitter.</translation>
    </message>
    <message>
        <source>No example network</source>
        <translation>Pas de réseau d’exemple</translation>
    </message>
    <message>
        <source>serial:DEVICE</source>
        <translation>serial:PÉRIPHÉRIQUE</translation>
    </message>
    <message>
        <source>B</source>
        <translation>B</translation>
    </message>
    <message>
        <source>Follow the evolution job in this directory read-only (a cluster job&apos;s shared directory): its charts grow as its files do.</source>
        <translation>Suivre en lecture seule la tâche d’évolution de ce dossier (le dossier partagé d’une tâche de grappe) : ses graphiques croissent avec ses fichiers.</translation>
    </message>
    <message>
        <source>arbib-workbench: --watch-job and --evolve exclude each other</source>
        <translation>arbib-workbench : --watch-job et --evolve s’excluent</translation>
    </message>
    <message>
        <source>%1: --watch-job: not an existing directory</source>
        <translation>%1 : --watch-job : pas un dossier existant</translation>
    </message>
    <message>
        <source>Drive a real robot on this serial device: a Khepera (serial:/dev/ttyUSB0, serial:/tmp/khepera) or an e-puck (epuck-serial:/dev/rfcomm0).</source>
        <translation>Piloter un robot réel sur ce périphérique série : un Khepera (serial:/dev/ttyUSB0, serial:/tmp/khepera) ou un e-puck (epuck-serial:/dev/rfcomm0).</translation>
    </message>
    <message>
        <source>Baud rate of --robot (Khepera: 9600, 19200, 38400, 57600, 115200, default 38400; e-puck: default 115200).</source>
        <translation>Débit de --robot (Khepera : 9600, 19200, 38400, 57600, 115200, 38400 par défaut ; e-puck : 115200 par défaut).</translation>
    </message>
</context>
</TS>
