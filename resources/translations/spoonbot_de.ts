<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>CaregiverPhase</name>
    <message>
        <location filename="../../core/session/caregiverphase.cpp" line="+27"/>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>To bowl</source>
        <translation>Zur Schale</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scooping</source>
        <translation>Schöpfen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>To mouth</source>
        <translation>Zum Mund</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Waiting</source>
        <translation>Warten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Returning</source>
        <translation>Zurück</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Done</source>
        <translation>Fertig</translation>
    </message>
</context>
<context>
    <name>PortDiscovery</name>
    <message>
        <location filename="../../core/link/portdiscovery.cpp" line="+50"/>
        <source>Simulated robot</source>
        <translation>Simulierter Roboter</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../../ui/engineering/curvecharts.cpp" line="+27"/>
        <source>position q [°]</source>
        <translation>Position q [°]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>velocity v [°/s]</source>
        <translation>Geschwindigkeit v [°/s]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>acceleration a [°/s²]</source>
        <translation>Beschleunigung a [°/s²]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>jerk j [°/s³]</source>
        <translation>Ruck j [°/s³]</translation>
    </message>
</context>
<context>
    <name>SceneRenderer</name>
    <message>
        <location filename="../../ui/view3d/scenerenderer.cpp" line="+184"/>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bowl %1</source>
        <translation>Schale %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mouth</source>
        <translation>Mund</translation>
    </message>
</context>
<context>
    <name>spoonbot::ArmView3D</name>
    <message>
        <location filename="../../ui/view3d/armview3d.cpp" line="+26"/>
        <source>Reset view</source>
        <translation>Ansicht zurücksetzen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>3D arm view and playback</source>
        <translation>3D-Ansicht des Arms und Wiedergabe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reset the 3D view</source>
        <translation>3D-Ansicht zurücksetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Back to the default camera (also: double-click the view, or Home)</source>
        <translation>Zurück zur Standardkamera (auch: Doppelklick in die Ansicht oder Pos1)</translation>
    </message>
</context>
<context>
    <name>spoonbot::ArmViewport</name>
    <message>
        <location filename="../../ui/view3d/armviewport.cpp" line="+28"/>
        <source>3D view of the arm</source>
        <translation>3D-Ansicht des Arms</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drag to turn, right-drag to move, wheel to zoom, double-click or Home to reset. Arrow keys turn, + and - zoom.</source>
        <translation>Ziehen zum Drehen, mit rechter Maustaste ziehen zum Verschieben, Mausrad zum Zoomen, Doppelklick oder Pos1 zum Zurücksetzen. Pfeiltasten drehen, + und - zoomen.</translation>
    </message>
    <message>
        <location line="+67"/>
        <source>Grid %1 mm. Drag: turn; right-drag: move; wheel: zoom; double-click: reset.</source>
        <translation>Raster %1 mm. Ziehen: drehen; rechts ziehen: schieben; Rad: zoomen; Doppelklick: zurücksetzen.</translation>
    </message>
</context>
<context>
    <name>spoonbot::BoundaryEditor</name>
    <message>
        <location filename="../../ui/engineering/boundaryeditor.cpp" line="+22"/>
        <source>v(0) [°/s]</source>
        <translation>v(0) [°/s]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>v(T) [°/s]</source>
        <translation>v(T) [°/s]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>a(0) [°/s²]</source>
        <translation>a(0) [°/s²]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>a(T) [°/s²]</source>
        <translation>a(T) [°/s²]</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>J%1</source>
        <translation>J%1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Boundary velocities and accelerations</source>
        <translation>Randgeschwindigkeiten und -beschleunigungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rates at the start and end of a single move; all zero is rest to rest.</source>
        <translation>Geschwindigkeiten und Beschleunigungen am Anfang und Ende einer Einzelbewegung; alle null bedeutet aus dem Stillstand in den Stillstand.</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>&quot;%1&quot; is not a number; 0 is used</source>
        <translation>„%1“ ist keine Zahl; 0 wird verwendet</translation>
    </message>
</context>
<context>
    <name>spoonbot::CaregiverScreen</name>
    <message>
        <location filename="../../ui/caregiver/caregiverscreen.cpp" line="+59"/>
        <location line="+2"/>
        <location line="+306"/>
        <location line="+1"/>
        <source>Bowl %1</source>
        <translation>Schale %1</translation>
    </message>
    <message>
        <location line="-299"/>
        <location line="+1"/>
        <source>Feed</source>
        <translation>Essen geben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Space or Enter</source>
        <translation>Leertaste oder Eingabetaste</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Done</source>
        <translation>Fertig</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Done: take the spoon back</source>
        <translation>Fertig: Löffel zurücknehmen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The person has eaten: the spoon goes back (Space or Enter)</source>
        <translation>Die Person hat gegessen: Der Löffel fährt zurück (Leertaste oder Eingabetaste)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Why Feed is not available</source>
        <translation>Warum „Essen geben“ nicht verfügbar ist</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Step %1: %2</source>
        <translation>Schritt %1: %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Progress of the feeding</source>
        <translation>Fortschritt beim Essengeben</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+271"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location line="-270"/>
        <source>Pause or continue</source>
        <translation>Anhalten oder fortsetzen</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>The spoon could not be brought back. %1</source>
        <translation>Der Löffel konnte nicht zurückgebracht werden. %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Take the spoon back</source>
        <translation>Löffel zurücknehmen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Slowly out the way it came, then home (Space or Enter)</source>
        <translation>Langsam auf demselben Weg zurück, dann in die Grundstellung (Leertaste oder Eingabetaste)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Go home</source>
        <translation>Zur Grundstellung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Slowly straight home from where it stopped</source>
        <translation>Langsam von der Stelle, an der er gestoppt hat, direkt in die Grundstellung</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+69"/>
        <source>Options</source>
        <translation>Optionen</translation>
    </message>
    <message>
        <location line="-66"/>
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Gentle (slow and calm)</source>
        <translation>Sanft (langsam und ruhig)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Normal</source>
        <translation>Normal</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fast</source>
        <translation>Schnell</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>At the mouth</source>
        <translation>Am Mund</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Wait until I press Done</source>
        <translation>Warten, bis ich „Fertig“ drücke</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Wait %1 seconds, then return</source>
        <translation>%1 Sekunden warten, dann zurück</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Controls</source>
        <translation>Bedienung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Touch and keyboard (Space = Feed, arrows = bowl)</source>
        <translation>Touch und Tastatur (Leertaste = Essen geben, Pfeiltasten = Schale)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>One switch: bowls light up in turn, press to feed</source>
        <translation>Ein Taster: Schalen leuchten nacheinander auf, drücken gibt Essen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Two switches: Space = next bowl, Enter = feed</source>
        <translation>Zwei Taster: Leertaste = nächste Schale, Eingabetaste = Essen geben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Speed:</source>
        <translation>Geschwindigkeit:</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>At the mouth:</source>
        <translation>Am Mund:</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Controls:</source>
        <translation>Bedienung:</translation>
    </message>
    <message>
        <location line="+93"/>
        <source>Feed could not start. %1 Teach the poses again on the Teach screen.</source>
        <translation>„Essen geben“ konnte nicht starten. %1 Lernen Sie die Positionen unter Einlernen neu ein.</translation>
    </message>
    <message>
        <location line="+88"/>
        <source>The spoon is at the mouth. Press Done when the person has eaten.</source>
        <translation>Der Löffel ist am Mund. Drücken Sie „Fertig“, wenn die Person gegessen hat.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Ready. Press Feed for bowl %1.</source>
        <translation>Bereit. Drücken Sie „Essen geben“ für Schale %1.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Bowl %1 is not taught yet</source>
        <translation>Schale %1 ist noch nicht eingelernt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bowl %1
(not taught)</source>
        <translation>Schale %1
(nicht eingelernt)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Continue</source>
        <translation>Weiter</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>now</source>
        <translation>jetzt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>done</source>
        <translation>erledigt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>to come</source>
        <translation>folgt noch</translation>
    </message>
</context>
<context>
    <name>spoonbot::CompareInputsPanel</name>
    <message>
        <location filename="../../ui/engineering/compareinputspanel.cpp" line="+21"/>
        <source>Paper Table VII move (J5 −101° → 0.5°, 6 s)</source>
        <translation>Bewegung aus Paper-Tabelle VII (J5 −101° → 0.5°, 6 s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Load the paper&apos;s Table VII move</source>
        <translation>Bewegung aus Tabelle VII des Papers laden</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Goal</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Boundary rates (single move)</source>
        <translation>Randbedingungen (Einzelbewegung)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Duration [s]</source>
        <translation>Dauer [s]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>From limits (shortest)</source>
        <translation>Aus Grenzwerten (kürzeste)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Duration from the joint limits</source>
        <translation>Dauer aus den Gelenkgrenzwerten</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Via saved poses (cycle: stop at each / smooth)</source>
        <translation>Über gespeicherte Posen (Zyklus: Halt an jeder / glatt)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Via poses</source>
        <translation>Zwischenposen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Checked poses are passed in list order between start and goal.</source>
        <translation>Angehakte Posen werden in Listenreihenfolge zwischen Start und Ziel durchfahren.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Also the smooth (min-jerk) path</source>
        <translation>Auch die glatte Bahn (minimaler Ruck)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Compare the smooth path through the via poses</source>
        <translation>Glatte Bahn durch die Zwischenposen vergleichen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Show joints</source>
        <translation>Gelenke anzeigen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>J%1</source>
        <translation>J%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Show joint %1</source>
        <translation>Gelenk %1 anzeigen</translation>
    </message>
</context>
<context>
    <name>spoonbot::CurveCharts</name>
    <message>
        <location filename="../../ui/engineering/curvecharts.cpp" line="+33"/>
        <source>time t [s]</source>
        <translation>Zeit t [s]</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 chart</source>
        <translation>Diagramm %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Point at a curve to read its value.</source>
        <translation>Zeigen Sie auf eine Kurve, um ihren Wert abzulesen.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Curve read-out</source>
        <translation>Abgelesener Kurvenwert</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>%1 J%2</source>
        <translation>%1 J%2</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1: t = %2 s, %3 = %4 %5</source>
        <translation>%1: t = %2 s, %3 = %4 %5</translation>
    </message>
</context>
<context>
    <name>spoonbot::EngineeringScreen</name>
    <message>
        <location filename="../../ui/engineering/engineeringscreen.cpp" line="+38"/>
        <source>Comparison inputs</source>
        <translation>Eingaben für den Vergleich</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Compare profiles</source>
        <translation>Profile vergleichen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Measured vs planned</source>
        <translation>Gemessen vs. geplant</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Engineering views</source>
        <translation>Technikansichten</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Curve to run on the robot</source>
        <translation>Kurve, die der Roboter fahren soll</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Curve to run:</source>
        <translation>Auszuführende Kurve:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Run on robot</source>
        <translation>Ausführen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run the chosen curve on the robot</source>
        <translation>Gewählte Kurve am Roboter ausführen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move to start</source>
        <translation>Zum Start</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move the arm gently to where the chosen curve starts</source>
        <translation>Arm sanft zum Startpunkt der gewählten Kurve fahren</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Export CSV…</source>
        <translation>CSV-Export…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>CSV samples (*.csv)</source>
        <translation>CSV-Abtastwerte (*.csv)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export JSON…</source>
        <translation>JSON-Export…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>JSON samples and metrics (*.json)</source>
        <translation>JSON-Abtastwerte und Kennzahlen (*.json)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export PNG…</source>
        <translation>PNG-Export…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>PNG image (*.png)</source>
        <translation>PNG-Bild (*.png)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export SVG…</source>
        <translation>SVG-Export…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>SVG drawing (*.svg)</source>
        <translation>SVG-Zeichnung (*.svg)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Engineering status</source>
        <translation>Status der Technikansicht</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>%1 of %2 curves could not be planned: see the table.</source>
        <translation>%1 von %2 Kurven konnten nicht geplant werden: siehe Tabelle.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Planned %1 curves in %2 ms.</source>
        <translation>%1 Kurven in %2 ms geplant.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Telemetry arrived, but no curve was run from this screen.</source>
        <translation>Telemetrie empfangen, aber von dieser Ansicht aus wurde keine Kurve ausgeführt.</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Asked the robot to run %1 (%2 s).</source>
        <translation>Roboter angewiesen, %1 auszuführen (%2 s).</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>The robot refused the curve: the arm is not where it starts (joint %1). Press Move to start, then Run on robot. (%2)</source>
        <translation>Der Roboter hat die Kurve abgelehnt: Der Arm steht nicht an ihrem Startpunkt (Gelenk %1). Drücken Sie „Zum Start“, dann „Ausführen“. (%2)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The robot refused the curve: %1</source>
        <translation>Der Roboter hat die Kurve abgelehnt: %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Moving the arm gently to the start of %1…</source>
        <translation>Der Arm fährt sanft zum Startpunkt von %1…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The arm cannot move to the start: %1</source>
        <translation>Der Arm kann nicht zum Startpunkt fahren: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The arm is at the start of %1. Press Run on robot.</source>
        <translation>Der Arm steht am Startpunkt von %1. Drücken Sie „Ausführen“.</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>spoonbot profile comparison</source>
        <translation>spoonbot-Profilvergleich</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Wrote %1.</source>
        <translation>%1 geschrieben.</translation>
    </message>
</context>
<context>
    <name>spoonbot::JogPanel</name>
    <message>
        <location filename="../../ui/teach/jogpanel.cpp" line="+31"/>
        <source>Joints [°]</source>
        <translation>Gelenke [°]</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Joint %1 slider</source>
        <translation>Schieberegler Gelenk %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Joint %1 angle in degrees</source>
        <translation>Winkel von Gelenk %1 in Grad</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Joint %1</source>
        <translation>Gelenk %1</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Move the spoon (kept level)</source>
        <translation>Löffel bewegen (bleibt waagerecht)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Up</source>
        <translation>Hoch</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Down</source>
        <translation>Runter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Left</source>
        <translation>Links</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Right</source>
        <translation>Rechts</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Away</source>
        <translation>Vor</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Toward</source>
        <translation>Zurück</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Spoon %1</source>
        <translation>Löffel %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Step size</source>
        <translation>Schrittweite</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Step:</source>
        <translation>Schritt:</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>Try Up or Down first.</source>
        <translation>Versuchen Sie zuerst „Hoch“ oder „Runter“.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Try another direction or a smaller step.</source>
        <translation>Versuchen Sie eine andere Richtung oder eine kleinere Schrittweite.</translation>
    </message>
</context>
<context>
    <name>spoonbot::JointVectorEditor</name>
    <message>
        <location filename="../../ui/engineering/jointvectoreditor.cpp" line="+16"/>
        <source>typed angles</source>
        <translation>eingegebene Winkel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 saved pose</source>
        <translation>%1: gespeicherte Pose</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pose</source>
        <translation>Pose</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 joint %2 [deg]</source>
        <translation>%1 Gelenk %2 [deg]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Joint %1, %2° to %3°</source>
        <translation>Gelenk %1, %2° bis %3°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>J%1</source>
        <translation>J%1</translation>
    </message>
</context>
<context>
    <name>spoonbot::MainWindow</name>
    <message>
        <location filename="../../ui/mainwindow.cpp" line="+45"/>
        <source>spoonbot</source>
        <translation>spoonbot</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Screens</source>
        <translation>Ansichten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Feed</source>
        <translation>Essen geben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Teach</source>
        <translation>Einlernen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Engineering</source>
        <translation>Technik</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>3D view</source>
        <translation>3D-Ansicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>%1 (not saved: %2)</source>
        <translation>%1 (nicht gespeichert: %2)</translation>
    </message>
    <message>
        <location line="+69"/>
        <source>Not connected</source>
        <translation>Nicht verbunden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Not connected. %1</source>
        <translation>Nicht verbunden. %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Connecting…</source>
        <translation>Verbindung wird hergestellt…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 — firmware %2</source>
        <translation>%1 — Firmware %2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Moving — %1</source>
        <translation>In Bewegung — %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>STOPPED — the arm holds still. Press Clear stop when it is safe.</source>
        <translation>GESTOPPT — der Arm steht still. Drücken Sie „Stopp aufheben“, wenn es sicher ist.</translation>
    </message>
    <message>
        <source>STOP button pressed on the robot — the arm holds still.</source>
        <translation>STOPP-Taster am Roboter gedrückt — der Arm steht still.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Fault: %1</source>
        <translation>Störung: %1</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>none chosen</source>
        <translation>keines gewählt</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Home</source>
        <translation>Grundstellung</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Bowl %1</source>
        <translation>Schale %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Mouth</source>
        <translation>Mund</translation>
    </message>
</context>
<context>
    <name>spoonbot::MeasuredView</name>
    <message>
        <location filename="../../ui/engineering/measuredview.cpp" line="+27"/>
        <source>Measured vs planned joint angle</source>
        <translation>Gemessener vs. geplanter Gelenkwinkel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Measured versus planned chart</source>
        <translation>Diagramm gemessen gegenüber geplant</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run a curve on the robot to compare what it did with the plan.</source>
        <translation>Führen Sie eine Kurve am Roboter aus, um seine Bewegung mit dem Plan zu vergleichen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tracking summary</source>
        <translation>Zusammenfassung der Folgegenauigkeit</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>time t [s]</source>
        <translation>Zeit t [s]</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>joint angle q [°]</source>
        <translation>Gelenkwinkel q [°]</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>J%1 planned</source>
        <translation>J%1 geplant</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>J%1 setpoint</source>
        <translation>J%1 Sollwert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>J%1 measured</source>
        <translation>J%1 gemessen</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1 samples over %2 s. Largest setpoint deviation from the plan: %3° (J%4).</source>
        <translation>%1 Abtastwerte über %2 s. Größte Abweichung des Sollwerts vom Plan: %3° (J%4).</translation>
    </message>
    <message>
        <location line="+8"/>
        <source> Largest measured deviation: %1° (J%2).</source>
        <translation> Größte gemessene Abweichung: %1° (J%2).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> The arm reports no measured angles.</source>
        <translation> Der Arm meldet keine gemessenen Winkel.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> IMU: largest deviation from 1 g is %1 m/s².</source>
        <translation> IMU: Die größte Abweichung von 1 g beträgt %1 m/s².</translation>
    </message>
</context>
<context>
    <name>spoonbot::MessageLine</name>
    <message>
        <location filename="../../ui/messageline.cpp" line="+18"/>
        <location line="+3"/>
        <source>Details</source>
        <translation>Details</translation>
    </message>
</context>
<context>
    <name>spoonbot::MetricsTable</name>
    <message>
        <location filename="../../ui/engineering/metricstable.cpp" line="+26"/>
        <source>Curve</source>
        <translation>Kurve</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Joint</source>
        <translation>Gelenk</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>T [s]</source>
        <translation>T [s]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>peak |v| [°/s]</source>
        <translation>max |v| [°/s]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>at t [s]</source>
        <translation>bei t [s]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>peak |a| [°/s²]</source>
        <translation>max |a| [°/s²]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>peak |j| [°/s³]</source>
        <translation>max |j| [°/s³]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>v(0) [°/s]</source>
        <translation>v(0) [°/s]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>v(T/2) [°/s]</source>
        <translation>v(T/2) [°/s]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>v(T) [°/s]</source>
        <translation>v(T) [°/s]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>a(0) [°/s²]</source>
        <translation>a(0) [°/s²]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>a(T/2) [°/s²]</source>
        <translation>a(T/2) [°/s²]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>a(T) [°/s²]</source>
        <translation>a(T) [°/s²]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>tilt [°]</source>
        <translation>Neigung [°]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>spill [°]</source>
        <translation>Verschütten [°]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>limits</source>
        <translation>Grenzwerte</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Metrics of the compared curves</source>
        <translation>Kennzahlen der verglichenen Kurven</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>not planned: %1</source>
        <translation>nicht geplant: %1</translation>
    </message>
    <message>
        <location line="+14"/>
        <location line="+50"/>
        <source>J%1</source>
        <translation>J%1</translation>
    </message>
    <message>
        <location line="-36"/>
        <source>within</source>
        <translation>eingehalten</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>unbounded</source>
        <translation>unbegrenzt</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>broken: %1</source>
        <translation>verletzt: %1</translation>
    </message>
</context>
<context>
    <name>spoonbot::ModelTable</name>
    <message>
        <location filename="../../ui/settings/modeltable.cpp" line="+67"/>
        <source>a [mm]</source>
        <translation>a [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>α [°]</source>
        <translation>α [°]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>d [mm]</source>
        <translation>d [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>θ offset [°]</source>
        <translation>θ-Offset [°]</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Min [°]</source>
        <translation>Min [°]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max [°]</source>
        <translation>Max [°]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Velocity [°/s]</source>
        <translation>Geschw. [°/s]</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Acceleration [°/s²]</source>
        <translation>Beschl. [°/s²]</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Jerk [°/s³]</source>
        <translation>Ruck [°/s³]</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Zero pulse [µs]</source>
        <translation>Nullimpuls [µs]</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>µs per °</source>
        <translation>µs pro °</translation>
    </message>
    <message>
        <location line="-64"/>
        <source>Joint %1</source>
        <translation>Gelenk %1</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Joint %1, %2: &quot;%3&quot; is not a number.</source>
        <translation>Gelenk %1, %2: „%3“ ist keine Zahl.</translation>
    </message>
</context>
<context>
    <name>spoonbot::PlainWords</name>
    <message>
        <location filename="../../ui/plainwords.cpp" line="+30"/>
        <source>No robot is plugged in at %1. Check the cable, then press Connect.</source>
        <translation>An %1 ist kein Roboter angeschlossen. Prüfen Sie das Kabel und drücken Sie dann „Verbinden“.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Another program is using %1. Close it, then press Connect.</source>
        <translation>Ein anderes Programm verwendet %1. Schließen Sie es und drücken Sie dann „Verbinden“.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>This computer does not allow spoonbot to open %1. See Details.</source>
        <translation>Dieser Computer erlaubt spoonbot nicht, %1 zu öffnen. Siehe Details.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The board at %1 does not answer as a spoonbot robot.</source>
        <translation>Die Platine an %1 antwortet nicht wie ein spoonbot-Roboter.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The robot&apos;s firmware is too old or too new for this program.</source>
        <translation>Die Firmware des Roboters ist zu alt oder zu neu für dieses Programm.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The robot did not accept the robot configuration.</source>
        <translation>Der Roboter hat die Roboterkonfiguration nicht angenommen.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The robot refused the move.</source>
        <translation>Der Roboter hat die Bewegung abgelehnt.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The robot refused a command.</source>
        <translation>Der Roboter hat einen Befehl abgelehnt.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The robot stopped itself because of a fault.</source>
        <translation>Der Roboter hat sich wegen einer Störung selbst gestoppt.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The robot stopped answering.</source>
        <translation>Der Roboter antwortet nicht mehr.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The robot restarted.</source>
        <translation>Der Roboter wurde neu gestartet.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The connection to the robot was lost. Check the cable.</source>
        <translation>Die Verbindung zum Roboter ist abgebrochen. Prüfen Sie das Kabel.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The arm can&apos;t reach further that way.</source>
        <translation>Weiter reicht der Arm in diese Richtung nicht.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Joint %1 of the arm can&apos;t turn further that way.</source>
        <translation>Gelenk %1 des Arms kann sich nicht weiter in diese Richtung drehen.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A joint of the arm can&apos;t turn further that way.</source>
        <translation>Ein Gelenk des Arms kann sich nicht weiter in diese Richtung drehen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The arm can&apos;t move the spoon that way from this pose.</source>
        <translation>Aus dieser Position kann der Arm den Löffel nicht in diese Richtung bewegen.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The arm can&apos;t move there.</source>
        <translation>Der Arm kann sich nicht dorthin bewegen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>the disk is full</source>
        <translation>der Datenträger ist voll</translation>
    </message>
</context>
<context>
    <name>spoonbot::PlaybackBar</name>
    <message>
        <location filename="../../ui/view3d/playbackbar.cpp" line="+22"/>
        <source>Play or pause the plan</source>
        <translation>Plan abspielen oder anhalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+39"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location line="-38"/>
        <source>Plan time</source>
        <translation>Planzeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drag to show the arm at any time of the plan</source>
        <translation>Ziehen, um den Arm zu jedem Zeitpunkt des Plans zu zeigen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Plan time and duration</source>
        <translation>Planzeit und Dauer</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+27"/>
        <source>%1 s / %2 s</source>
        <translation>%1 s / %2 s</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Play</source>
        <translation>Abspielen</translation>
    </message>
</context>
<context>
    <name>spoonbot::ProfileBar</name>
    <message>
        <location filename="../../ui/teach/profilebar.cpp" line="+20"/>
        <source>User profile</source>
        <translation>Benutzerprofil</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>User profile:</source>
        <translation>Benutzerprofil:</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>New…</source>
        <translation>Neu…</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+49"/>
        <source>New profile</source>
        <translation>Neues Profil</translation>
    </message>
    <message>
        <location line="-48"/>
        <source>Rename…</source>
        <translation>Umbenennen…</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+61"/>
        <source>Rename profile</source>
        <translation>Profil umbenennen</translation>
    </message>
    <message>
        <location line="-60"/>
        <source>Duplicate…</source>
        <translation>Duplizieren…</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+73"/>
        <source>Duplicate profile</source>
        <translation>Profil duplizieren</translation>
    </message>
    <message>
        <location line="-72"/>
        <source>Delete…</source>
        <translation>Löschen…</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+89"/>
        <source>Delete profile</source>
        <translation>Profil löschen</translation>
    </message>
    <message>
        <location line="-66"/>
        <source>No user profile yet: press New… to create one.</source>
        <translation>Noch kein Benutzerprofil: Drücken Sie „Neu…“, um eines anzulegen.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Profile &quot;%1&quot; could not be read, so it was not used and the file was kept as it is: %2</source>
        <translation>Das Profil „%1“ konnte nicht gelesen werden. Es wurde daher nicht verwendet, und die Datei bleibt unverändert: %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Profile &quot;%1&quot; is in use.</source>
        <translation>Das Profil „%1“ wird verwendet.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Name of the person:</source>
        <translation>Name der Person:</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>New name:</source>
        <translation>Neuer Name:</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Name of the copy:</source>
        <translation>Name der Kopie:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (copy)</source>
        <translation>%1 (Kopie)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Delete the profile &quot;%1&quot; and all its taught poses? This cannot be undone.</source>
        <translation>Das Profil „%1“ und alle eingelernten Positionen löschen? Das kann nicht rückgängig gemacht werden.</translation>
    </message>
</context>
<context>
    <name>spoonbot::ProfilePicker</name>
    <message>
        <location filename="../../ui/engineering/profilepicker.cpp" line="+19"/>
        <source>parabolic (paper)</source>
        <translation>parabolisch (Paper)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>cubic</source>
        <translation>kubisch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>quintic</source>
        <translation>quintisch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>septic</source>
        <translation>septisch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nonic</source>
        <translation>nonisch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>trapezoidal (LSPB)</source>
        <translation>trapezförmig (LSPB)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>cycloidal</source>
        <translation>zykloidisch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>S-curve</source>
        <translation>S-Kurve</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Profiles</source>
        <translation>Bewegungsprofile</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Compare %1</source>
        <translation>%1 vergleichen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>poly:N</source>
        <translation>poly:N</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Compare a polynomial of order N</source>
        <translation>Polynom der Ordnung N vergleichen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>N = </source>
        <translation>N = </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Polynomial order N</source>
        <translation>Polynomordnung N</translation>
    </message>
</context>
<context>
    <name>spoonbot::SettingsScreen</name>
    <message>
        <location filename="../../ui/settings/settingsscreen.cpp" line="+27"/>
        <source>Settings message</source>
        <translation>Meldung der Einstellungen</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Connection</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+3"/>
        <source>Robot port</source>
        <translation>Anschluss des Roboters</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Look again</source>
        <translation>Erneut suchen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Look for robots again</source>
        <translation>Erneut nach Robotern suchen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Connect to the chosen robot</source>
        <translation>Mit dem gewählten Roboter verbinden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Disconnect</source>
        <translation>Trennen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Disconnect the robot</source>
        <translation>Verbindung zum Roboter trennen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Flash firmware</source>
        <translation>Firmware aufspielen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write the spoonbot firmware to the chosen Arduino</source>
        <translation>Die spoonbot-Firmware auf den gewählten Arduino schreiben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Robot:</source>
        <translation>Roboter:</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Firmware written. Press Connect.</source>
        <translation>Firmware geschrieben. Drücken Sie Verbinden.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The firmware was not written. See Details.</source>
        <translation>Die Firmware wurde nicht geschrieben. Siehe Details.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Robot configuration</source>
        <translation>Roboterkonfiguration</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>DH table: link length a, twist alpha, offset d, angle offset theta</source>
        <translation>DH-Tabelle: Gliedlänge a, Verwindung alpha, Versatz d, Winkelversatz theta</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Joint limits and calibration</source>
        <translation>Gelenkgrenzwerte und Kalibrierung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Check and apply</source>
        <translation>Prüfen und übernehmen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Check and apply the robot configuration</source>
        <translation>Roboterkonfiguration prüfen und übernehmen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Restore defaults</source>
        <translation>Standardwerte wiederherstellen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Restore the default robot configuration</source>
        <translation>Standard-Roboterkonfiguration wiederherstellen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Geometry (standard DH, paper eq. 9)</source>
        <translation>Geometrie (Standard-DH, Paper Gl. 9)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Joint limits and servo calibration</source>
        <translation>Gelenkgrenzwerte und Servokalibrierung</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>The simulated robot needs no firmware: choose the Arduino&apos;s port.</source>
        <translation>Der simulierte Roboter braucht keine Firmware: Wählen Sie den Anschluss des Arduino.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Writing the firmware to %1…</source>
        <translation>Firmware wird auf %1 geschrieben…</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Connecting to %1…</source>
        <translation>Verbindung mit %1 wird hergestellt…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Connected to %1, firmware %2.</source>
        <translation>Verbunden mit %1, Firmware %2.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source> Press Flash firmware to install the spoonbot firmware.</source>
        <translation> Drücken Sie „Firmware aufspielen“, um die spoonbot-Firmware zu installieren.</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+12"/>
        <source>Not applied: %1</source>
        <translation>Nicht übernommen: %1</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Applied and saved to %1. Reconnect the robot to send it.</source>
        <translation>Übernommen und in %1 gespeichert. Verbinden Sie den Roboter neu, um sie zu senden.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The built-in robot configuration is in use again.</source>
        <translation>Die eingebaute Roboterkonfiguration wird wieder verwendet.</translation>
    </message>
</context>
<context>
    <name>spoonbot::StopBar</name>
    <message>
        <location filename="../../ui/stopbar.cpp" line="+47"/>
        <source>STOP</source>
        <translation>STOPP</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the robot</source>
        <translation>Roboter stoppen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stops the arm at once (Esc). It stays stopped until you press Clear stop.</source>
        <translation>Stoppt den Arm sofort (Esc). Er bleibt gestoppt, bis Sie „Stopp aufheben“ drücken.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Clear stop</source>
        <translation>Stopp aufheben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Clear the stop</source>
        <translation>Stopp aufheben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The arm may move again after this</source>
        <translation>Danach darf sich der Arm wieder bewegen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Connection</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Robot state</source>
        <translation>Roboterzustand</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>User profile</source>
        <translation>Benutzerprofil</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Robot:</source>
        <translation>Roboter:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>State:</source>
        <translation>Zustand:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Profile:</source>
        <translation>Profil:</translation>
    </message>
</context>
<context>
    <name>spoonbot::TeachScreen</name>
    <message>
        <location filename="../../ui/teach/teachscreen.cpp" line="+46"/>
        <source>Teach message</source>
        <translation>Meldung beim Einlernen</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>The arm cannot move now.</source>
        <translation>Der Arm kann sich gerade nicht bewegen.</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Save this pose</source>
        <translation>Diese Position speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save as Home</source>
        <translation>Als Grundstellung speichern</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Save as home</source>
        <translation>Als Grundstellung speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save as Mouth</source>
        <translation>Als Mundposition speichern</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Save as mouth</source>
        <translation>Als Mundposition speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save as Bowl</source>
        <translation>Als Schale speichern</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Save as bowl</source>
        <translation>Als Schale speichern</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Bowl number</source>
        <translation>Nummer der Schale</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Bowl </source>
        <translation>Schale </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Dip depth in millimetres</source>
        <translation>Eintauchtiefe in Millimetern</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> mm deep</source>
        <translation> mm tief</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Scoop length in millimetres</source>
        <translation>Schöpflänge in Millimetern</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> mm scoop</source>
        <translation> mm Schöpfweg</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Test: move to a saved pose</source>
        <translation>Test: eine gespeicherte Position anfahren</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Move to %1</source>
        <translation>%1 anfahren</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Home</source>
        <translation>Grundstellung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Bowl %1</source>
        <translation>Schale %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mouth</source>
        <translation>Mund</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Choose or create a user profile first.</source>
        <translation>Wählen oder erstellen Sie zuerst ein Benutzerprofil.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>home</source>
        <translation>Grundstellung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>mouth</source>
        <translation>Mundposition</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>bowl %1</source>
        <translation>Schale %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Not saved as %1: the pose does not work for feeding. See Details.</source>
        <translation>Nicht als %1 gespeichert: Die Position eignet sich nicht zum Essengeben. Siehe Details.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The %1 pose was not saved: %2. The previous poses are kept.</source>
        <translation>Nicht als %1 gespeichert: %2. Die bisherigen Positionen bleiben erhalten.</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Cannot move to %1.</source>
        <translation>%1 kann nicht angefahren werden.</translation>
    </message>
    <message>
        <location line="+31"/>
        <location line="+2"/>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <location line="-45"/>
        <source>Saved as %1.</source>
        <translation>Als %1 gespeichert.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 is not taught yet.</source>
        <translation>%1 ist noch nicht eingelernt.</translation>
    </message>
</context>
<context>
    <name>spoonbot::session::FeedingSession</name>
    <message>
        <location filename="../../core/session/feedingsession.cpp" line="+59"/>
        <source>Stopped. Press Clear stop when it is safe.</source>
        <translation>Gestoppt. Drücken Sie Stopp aufheben, sobald es sicher ist.</translation>
    </message>
    <message>
        <source>The STOP button on the robot is pressed: release it, then press Clear stop.</source>
        <translation>Der STOPP-Taster am Roboter ist gedrückt: lösen Sie ihn, dann drücken Sie Stopp aufheben.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Robot fault: %1. Press Clear stop to try again.</source>
        <translation>Roboterfehler: %1. Drücken Sie Stopp aufheben, um es erneut zu versuchen.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The robot is not connected. Choose it on the Settings screen.</source>
        <translation>Der Roboter ist nicht verbunden. Wählen Sie ihn unter Einstellungen.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Connecting to the robot…</source>
        <translation>Verbindung zum Roboter wird hergestellt…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The arm is busy with a movement.</source>
        <translation>Der Arm führt gerade eine Bewegung aus.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Press Done first: the spoon is at the mouth.</source>
        <translation>Drücken Sie zuerst Fertig: Der Löffel ist am Mund.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The spoon did not get back home after the stop. Take the spoon back or send it home first.</source>
        <translation>Der Löffel ist nach dem Stopp nicht in die Grundstellung zurückgekehrt. Drücken Sie zuerst „Löffel zurücknehmen“ oder „Zur Grundstellung“.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Choose or create a user profile on the Teach screen.</source>
        <translation>Wählen oder erstellen Sie ein Benutzerprofil unter Einlernen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>home</source>
        <translation>Grundstellung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>bowl %1</source>
        <translation>Schale %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>mouth</source>
        <translation>Mundposition</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Not taught yet: %1. Teach it on the Teach screen.</source>
        <translation>Noch nicht eingelernt: %1. Lernen Sie es unter Einlernen ein.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <location line="+87"/>
        <source>There is nothing to bring back: the spoon is home.</source>
        <translation>Es gibt nichts zurückzubringen: Der Löffel ist in der Grundstellung.</translation>
    </message>
    <message>
        <location line="+190"/>
        <source>Not connected</source>
        <translation>Nicht verbunden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Connecting</source>
        <translation>Verbindet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Moving</source>
        <translation>In Bewegung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Paused</source>
        <translation>Angehalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Waiting for Done</source>
        <translation>Wartet auf Fertig</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stopped</source>
        <translation>Gestoppt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fault</source>
        <translation>Fehler</translation>
    </message>
</context>
<context>
    <name>spoonbot::session::ProfileStore</name>
    <message>
        <location filename="../../core/session/profilestore.cpp" line="+59"/>
        <source>%1: cannot read: %2</source>
        <translation>%1: kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: %2 bytes; a profile file has at most %3</source>
        <translation>%1: %2 Bytes; eine Profildatei hat höchstens %3</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1 was kept and not replaced: %2. Rename or delete that file first.</source>
        <translation>%1 wurde behalten und nicht ersetzt: %2. Benennen Sie diese Datei zuerst um oder löschen Sie sie.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: cannot create the profile folder</source>
        <translation>%1: Der Profilordner kann nicht angelegt werden</translation>
    </message>
    <message>
        <location line="+53"/>
        <source>%1: cannot delete</source>
        <translation>%1: kann nicht gelöscht werden</translation>
    </message>
</context>
</TS>
