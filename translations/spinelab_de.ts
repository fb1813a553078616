<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>main</name>
    <message>
        <source>SpineLab: whole-spine biomechanics planning workstation.
Without options, opens the workstation on PROJECT or on the built-in default spine template.</source>
        <translation>SpineLab: Planungsarbeitsplatz für die Biomechanik der ganzen Wirbelsäule.
Ohne Optionen öffnet sich der Arbeitsplatz mit PROJEKT oder mit der eingebauten Standard-Wirbelsäulenvorlage.</translation>
    </message>
    <message>
        <source>Render the spine, write it as a PNG image to &lt;file&gt; and exit.</source>
        <translation>Die Wirbelsäule rendern, als PNG-Bild nach &lt;Datei&gt; schreiben und beenden.</translation>
    </message>
    <message>
        <source>file</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>Standard view of the screenshot: anterior, posterior, left, right or superior (default: anterior).</source>
        <translation>Standardansicht des Bildschirmfotos: anterior, posterior, left, right oder superior (Vorgabe: anterior).</translation>
    </message>
    <message>
        <source>name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Size of the screenshot in pixels (default: 1200x1000).</source>
        <translation>Größe des Bildschirmfotos in Pixeln (Vorgabe: 1200x1000).</translation>
    </message>
    <message>
        <source>WxH</source>
        <translation>BxH</translation>
    </message>
    <message>
        <source>Capture the whole main window (panels and menus), not only the 3D view.</source>
        <translation>Das ganze Hauptfenster (Bereiche und Menüs) aufnehmen, nicht nur die 3D-Ansicht.</translation>
    </message>
    <message>
        <source>Show the landmarks A-E in the screenshot.</source>
        <translation>Die Landmarken A–E im Bildschirmfoto zeigen.</translation>
    </message>
    <message>
        <source>Select (highlight) a level or disc in the screenshot, e.g. L4 or L4-L5.</source>
        <translation>Ein Segment oder eine Bandscheibe im Bildschirmfoto auswählen (hervorheben), z. B. L4 oder L4-L5.</translation>
    </message>
    <message>
        <source>level</source>
        <translation>Segment</translation>
    </message>
    <message>
        <source>Spine project file (JSON) to open instead of the default template.</source>
        <translation>Wirbelsäulen-Projektdatei (JSON), die statt der Standardvorlage geöffnet wird.</translation>
    </message>
    <message>
        <source>Try &apos;spinelab --help&apos;.</source>
        <translation>Siehe &apos;spinelab --help&apos;.</translation>
    </message>
    <message>
        <source>Only one project can be opened; got: %1</source>
        <translation>Es kann nur ein Projekt geöffnet werden; angegeben: %1</translation>
    </message>
    <message>
        <source>Unknown view &quot;%1&quot;: use anterior, posterior, left, right or superior.</source>
        <translation>Unbekannte Ansicht „%1“: anterior, posterior, left, right oder superior verwenden.</translation>
    </message>
    <message>
        <source>Invalid size &quot;%1&quot;: use WIDTHxHEIGHT, e.g. 1200x1000 (64 to 8192 pixels).</source>
        <translation>Ungültige Größe „%1“: BREITExHÖHE verwenden, z. B. 1200x1000 (64 bis 8192 Pixel).</translation>
    </message>
    <message>
        <source>--view, --size, --whole-window, --landmarks and --select need --screenshot FILE.</source>
        <translation>--view, --size, --whole-window, --landmarks und --select benötigen --screenshot DATEI.</translation>
    </message>
    <message>
        <source>No display is available (DISPLAY is not set). Run SpineLab on a desktop, or on a server under a virtual display: xvfb-run -a -s &quot;-screen 0 1600x1000x24&quot; spinelab ...</source>
        <translation>Keine Anzeige verfügbar (DISPLAY ist nicht gesetzt). Starten Sie SpineLab auf einem Desktop oder auf einem Server mit virtueller Anzeige: xvfb-run -a -s &quot;-screen 0 1600x1000x24&quot; spinelab ...</translation>
    </message>
    <message>
        <source>No OpenGL</source>
        <translation>Kein OpenGL</translation>
    </message>
    <message>
        <source>Cannot Open Project</source>
        <translation>Projekt kann nicht geöffnet werden</translation>
    </message>
</context>
<context>
    <name>spine::app</name>
    <message>
        <source>No output file was given.</source>
        <translation>Es wurde keine Ausgabedatei angegeben.</translation>
    </message>
    <message>
        <source>Cannot write &quot;%1&quot;: the folder &quot;%2&quot; does not exist.</source>
        <translation>„%1“ kann nicht geschrieben werden: der Ordner „%2“ existiert nicht.</translation>
    </message>
    <message>
        <source>Cannot write &quot;%1&quot;: the folder &quot;%2&quot; is not writable.</source>
        <translation>„%1“ kann nicht geschrieben werden: der Ordner „%2“ ist nicht beschreibbar.</translation>
    </message>
    <message>
        <source>Cannot write &quot;%1&quot;: the file exists and is not writable.</source>
        <translation>„%1“ kann nicht geschrieben werden: die Datei existiert und ist nicht beschreibbar.</translation>
    </message>
    <message>
        <source>No OpenGL context could be created for the 3D view, so no screenshot was written.</source>
        <translation>Für die 3D-Ansicht konnte kein OpenGL-Kontext erzeugt werden, daher wurde kein Bildschirmfoto geschrieben.</translation>
    </message>
    <message>
        <source>Unknown level or disc &quot;%1&quot; (use e.g. C2, T8, L4, Sacrum, Pelvis or L4-L5).</source>
        <translation>Unbekanntes Segment oder unbekannte Bandscheibe „%1“ (z. B. C2, T8, L4, Sacrum, Pelvis oder L4-L5 verwenden).</translation>
    </message>
    <message>
        <source>The 3D view could not be rendered.</source>
        <translation>Die 3D-Ansicht konnte nicht gerendert werden.</translation>
    </message>
    <message>
        <source>Could not write &quot;%1&quot;: %2</source>
        <translation>„%1“ konnte nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>Default spine template</source>
        <translation>Standard-Wirbelsäulenvorlage</translation>
    </message>
    <message>
        <source>The project file &quot;%1&quot; does not exist.</source>
        <translation>Die Projektdatei „%1“ existiert nicht.</translation>
    </message>
    <message>
        <source>The project file &quot;%1&quot; cannot be read.</source>
        <translation>Die Projektdatei „%1“ kann nicht gelesen werden.</translation>
    </message>
    <message>
        <source>The built-in spine template could not be loaded: %1</source>
        <translation>Die eingebaute Wirbelsäulenvorlage konnte nicht geladen werden: %1</translation>
    </message>
    <message>
        <source>The project &quot;%1&quot; could not be opened: %2</source>
        <translation>Das Projekt „%1“ konnte nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is an older SpineLab document (%2). It was converted to a project; saving asks for a new file name, so the original file stays as it is.</source>
        <translation>„%1“ ist ein älteres SpineLab-Dokument (%2). Es wurde in ein Projekt umgewandelt; beim Speichern wird nach einem neuen Dateinamen gefragt, damit die Originaldatei unverändert bleibt.</translation>
    </message>
</context>
<context>
    <name>spine::app::Autosave</name>
    <message>
        <source>The autosave information &quot;%1&quot; could not be written.</source>
        <translation>Die Informationen der automatischen Sicherung „%1“ konnten nicht geschrieben werden.</translation>
    </message>
</context>
<context>
    <name>spine::app::MainWindow</name>
    <message>
        <source>Left drag: rotate · Shift+left or middle drag: pan · Wheel or right drag: zoom · Click: select</source>
        <translation>Links ziehen: drehen · Umschalt+links oder mittlere Taste ziehen: verschieben · Mausrad oder rechts ziehen: zoomen · Klick: auswählen</translation>
    </message>
    <message>
        <source>Under the cursor: %1 (click to select)</source>
        <translation>Unter dem Mauszeiger: %1 (zum Auswählen klicken)</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <source>Properties</source>
        <translation>Eigenschaften</translation>
    </message>
    <message>
        <source>Save &amp;Screenshot…</source>
        <translation>&amp;Bildschirmfoto speichern…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+S</source>
        <translation>Ctrl+Shift+S</translation>
    </message>
    <message>
        <source>Save the 3D view as a PNG image</source>
        <translation>Die 3D-Ansicht als PNG-Bild speichern</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Copy Properties</source>
        <translation>Eigenschaften &amp;kopieren</translation>
    </message>
    <message>
        <source>Copy the selected level&apos;s dimensions and landmarks to the clipboard</source>
        <translation>Abmessungen und Landmarken des ausgewählten Segments in die Zwischenablage kopieren</translation>
    </message>
    <message>
        <source>C&amp;lear Selection</source>
        <translation>Auswahl &amp;aufheben</translation>
    </message>
    <message>
        <source>&amp;Anterior</source>
        <translation>&amp;Anterior</translation>
    </message>
    <message>
        <source>Look at the front of the patient</source>
        <translation>Den Patienten von vorne betrachten</translation>
    </message>
    <message>
        <source>&amp;Posterior</source>
        <translation>&amp;Posterior</translation>
    </message>
    <message>
        <source>Look at the back of the patient</source>
        <translation>Den Patienten von hinten betrachten</translation>
    </message>
    <message>
        <source>&amp;Left Lateral</source>
        <translation>&amp;Links lateral</translation>
    </message>
    <message>
        <source>Look at the patient&apos;s left side</source>
        <translation>Die linke Seite des Patienten betrachten</translation>
    </message>
    <message>
        <source>&amp;Right Lateral</source>
        <translation>&amp;Rechts lateral</translation>
    </message>
    <message>
        <source>Look at the patient&apos;s right side</source>
        <translation>Die rechte Seite des Patienten betrachten</translation>
    </message>
    <message>
        <source>&amp;Superior</source>
        <translation>&amp;Kranial</translation>
    </message>
    <message>
        <source>Look down the spine from above</source>
        <translation>Von oben entlang der Wirbelsäule blicken</translation>
    </message>
    <message>
        <source>Reset &amp;View</source>
        <translation>Ansicht &amp;zurücksetzen</translation>
    </message>
    <message>
        <source>Fit the whole spine in the view</source>
        <translation>Die ganze Wirbelsäule in die Ansicht einpassen</translation>
    </message>
    <message>
        <source>Show &amp;Discs</source>
        <translation>&amp;Bandscheiben zeigen</translation>
    </message>
    <message>
        <source>Show &amp;Orientation Axes</source>
        <translation>&amp;Orientierungsachsen zeigen</translation>
    </message>
    <message>
        <source>Show Level &amp;Names</source>
        <translation>Segment&amp;namen zeigen</translation>
    </message>
    <message>
        <source>Label every level (C1–L5, sacrum) beside the spine</source>
        <translation>Jedes Segment (C1–L5, Kreuzbein) neben der Wirbelsäule beschriften</translation>
    </message>
    <message>
        <source>SpineLab &amp;Help</source>
        <translation>SpineLab-&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About SpineLab</source>
        <translation>&amp;Über SpineLab</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>Be&amp;reiche</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>System Default</source>
        <translation>Systemvorgabe</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>Views</source>
        <translation>Ansichten</translation>
    </message>
    <message>
        <source>Sacrum</source>
        <translation>Kreuzbein</translation>
    </message>
    <message>
        <source>Pelvis</source>
        <translation>Becken</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Joint %1</source>
        <translation>Gelenk %1</translation>
    </message>
    <message>
        <source>Disc %1</source>
        <translation>Bandscheibe %1</translation>
    </message>
    <message>
        <source>Nothing selected</source>
        <translation>Nichts ausgewählt</translation>
    </message>
    <message>
        <source>Selected: %1</source>
        <translation>Ausgewählt: %1</translation>
    </message>
    <message>
        <source>Save Screenshot</source>
        <translation>Bildschirmfoto speichern</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <source>Screenshot Not Saved</source>
        <translation>Bildschirmfoto nicht gespeichert</translation>
    </message>
    <message>
        <source>Screenshot saved to %1</source>
        <translation>Bildschirmfoto gespeichert unter %1</translation>
    </message>
    <message>
        <source>Properties of %1 copied to the clipboard</source>
        <translation>Eigenschaften von %1 in die Zwischenablage kopiert</translation>
    </message>
    <message>
        <source>SpineLab Help</source>
        <translation>SpineLab-Hilfe</translation>
    </message>
    <message>
        <source>About SpineLab</source>
        <translation>Über SpineLab</translation>
    </message>
    <message>
        <source>&lt;h3&gt;SpineLab %1&lt;/h3&gt;&lt;p&gt;A planning workstation for whole-spine biomechanics with a haptic interface, for spine surgeons, seating specialists and physiotherapy teachers.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Default spine template&lt;/b&gt;: a male subject of 1.78 m and 70 kg. Vertebral dimensions from Panjabi et al., &lt;i&gt;Spine&lt;/i&gt; 1991 (thoracic), 1992 (lumbar) and 1993 (articular facets), with published cervical, disc-height, segment-mass and sagittal-alignment data; every value and its citation is listed in the data files (resources/data/README.md).&lt;/p&gt;&lt;p&gt;Built with Qt %2 and VTK %3.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Not a medical device.&lt;/b&gt; For planning, research and teaching.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;SpineLab %1&lt;/h3&gt;&lt;p&gt;Ein Planungsarbeitsplatz für die Biomechanik der ganzen Wirbelsäule mit haptischer Schnittstelle, für Wirbelsäulenchirurgen, Sitzversorgungsspezialisten und Lehrende der Physiotherapie.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Standard-Wirbelsäulenvorlage&lt;/b&gt;: ein männlicher Proband mit 1,78 m und 70 kg. Wirbelabmessungen nach Panjabi et al., &lt;i&gt;Spine&lt;/i&gt; 1991 (thorakal), 1992 (lumbal) und 1993 (Gelenkfacetten), mit veröffentlichten Daten zu Halswirbeln, Bandscheibenhöhen, Segmentmassen und sagittaler Ausrichtung; jeder Wert und seine Quelle stehen in den Datendateien (resources/data/README.md).&lt;/p&gt;&lt;p&gt;Erstellt mit Qt %2 und VTK %3.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Kein Medizinprodukt.&lt;/b&gt; Für Planung, Forschung und Lehre.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
    <message>
        <source>The new language will be used the next time SpineLab starts.</source>
        <translation>Die neue Sprache wird beim nächsten Start von SpineLab verwendet.</translation>
    </message>
    <message>
        <source>Show &amp;Landmarks A–E</source>
        <translation>&amp;Landmarken A–E zeigen</translation>
    </message>
    <message>
        <source>Show the landmark points A–E of every vertebra, with a colour key</source>
        <translation>Die Landmarken A–E jedes Wirbels mit Farblegende zeigen</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <source>&lt;opened spine&gt;</source>
        <translation>&lt;geöffnete Wirbelsäule&gt;</translation>
    </message>
    <message>
        <source>Undo History</source>
        <translation>Rückgängig-Verlauf</translation>
    </message>
    <message>
        <source>Dimensions (mm, degrees)</source>
        <translation>Maße (mm, Grad)</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>&amp;Neu</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Speichern &amp;unter…</translation>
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
        <source>%1[*] — SpineLab</source>
        <translation>%1[*] — SpineLab</translation>
    </message>
    <message>
        <source>Unsaved Changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Start a new project on the default spine template with the example load cases</source>
        <translation>Ein neues Projekt mit der Standard-Wirbelsäulenvorlage und den Beispiel-Lastfällen beginnen</translation>
    </message>
    <message>
        <source>Open a SpineLab project (or an older spine file)</source>
        <translation>Ein SpineLab-Projekt (oder eine ältere Wirbelsäulendatei) öffnen</translation>
    </message>
    <message>
        <source>Save the project to its file</source>
        <translation>Das Projekt in seine Datei speichern</translation>
    </message>
    <message>
        <source>Save the project to a new file</source>
        <translation>Das Projekt in eine neue Datei speichern</translation>
    </message>
    <message>
        <source>The project &quot;%1&quot; has unsaved changes. Save them?</source>
        <translation>Das Projekt „%1“ hat ungespeicherte Änderungen. Speichern?</translation>
    </message>
    <message>
        <source>New Project</source>
        <translation>Neues Projekt</translation>
    </message>
    <message>
        <source>Open Project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <source>SpineLab projects (*.spinelab);;Older spine files (*.json);;All files (*)</source>
        <translation>SpineLab-Projekte (*.spinelab);;Ältere Wirbelsäulendateien (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Cannot Open Project</source>
        <translation>Projekt kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Project Not Saved</source>
        <translation>Projekt nicht gespeichert</translation>
    </message>
    <message>
        <source>patient</source>
        <translation>patient</translation>
    </message>
    <message>
        <source>Save Project As</source>
        <translation>Projekt speichern unter</translation>
    </message>
    <message>
        <source>SpineLab projects (*.spinelab)</source>
        <translation>SpineLab-Projekte (*.spinelab)</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>Load Cases</source>
        <translation>Lastfälle</translation>
    </message>
    <message>
        <source>&amp;Solve Load Case</source>
        <translation>Lastfall &amp;lösen</translation>
    </message>
    <message>
        <source>Check and solve the selected load case on the spine model</source>
        <translation>Den ausgewählten Lastfall prüfen und am Wirbelsäulenmodell lösen</translation>
    </message>
    <message>
        <source>&amp;Cancel Solve</source>
        <translation>Berechnung a&amp;bbrechen</translation>
    </message>
    <message>
        <source>Ctrl+.</source>
        <translation>Ctrl+.</translation>
    </message>
    <message>
        <source>Stop the running solve after the current step</source>
        <translation>Die laufende Berechnung nach dem aktuellen Schritt anhalten</translation>
    </message>
    <message>
        <source>Solving… %p%</source>
        <translation>Berechnung… %p%</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Automatische Sicherung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>&amp;Analysis</source>
        <translation>A&amp;nalyse</translation>
    </message>
    <message>
        <source>Show &amp;Load Cases</source>
        <translation>Lastfälle &amp;zeigen</translation>
    </message>
    <message>
        <source>A solve is already running.</source>
        <translation>Eine Berechnung läuft bereits.</translation>
    </message>
    <message>
        <source>Nothing to Solve</source>
        <translation>Nichts zu berechnen</translation>
    </message>
    <message>
        <source>The project has no load case. Add one in the Load Cases panel.</source>
        <translation>Das Projekt hat keinen Lastfall. Fügen Sie im Bereich „Lastfälle“ einen hinzu.</translation>
    </message>
    <message>
        <source>Load Case Not Ready</source>
        <translation>Lastfall nicht bereit</translation>
    </message>
    <message>
        <source>The load case &quot;%1&quot; cannot be solved yet:

• %2</source>
        <translation>Der Lastfall „%1“ kann noch nicht gelöst werden:

• %2</translation>
    </message>
    <message>
        <source>Solving &quot;%1&quot;…</source>
        <translation>„%1“ wird gelöst…</translation>
    </message>
    <message>
        <source>Cancelling after the current step…</source>
        <translation>Abbruch nach dem aktuellen Schritt…</translation>
    </message>
    <message>
        <source>Load Case Not Solved</source>
        <translation>Lastfall nicht gelöst</translation>
    </message>
    <message>
        <source>&quot;%1&quot; cancelled: %2</source>
        <translation>„%1“ abgebrochen: %2</translation>
    </message>
    <message>
        <source>Solve Failed</source>
        <translation>Berechnung fehlgeschlagen</translation>
    </message>
    <message>
        <source>The solve of &quot;%1&quot; did not converge: %2
The results up to the last converged step are shown.</source>
        <translation>Die Berechnung von „%1“ ist nicht konvergiert: %2
Die Ergebnisse bis zum letzten konvergierten Schritt werden gezeigt.</translation>
    </message>
    <message numerus="yes">
        <source>&quot;%1&quot; solved: %n step(s), %2 Newton iterations.</source>
        <translation>
            <numerusform>„%1“ gelöst: %n Schritt, %2 Newton-Iterationen.</numerusform>
            <numerusform>„%1“ gelöst: %n Schritte, %2 Newton-Iterationen.</numerusform>
        </translation>
    </message>
    <message>
        <source>Take &amp;Snapshot of the Spine…</source>
        <translation>&amp;Momentaufnahme der Wirbelsäule anlegen…</translation>
    </message>
    <message>
        <source>Keep a named copy of the spine as it is now in the project (e.g. &quot;before correction&quot;)</source>
        <translation>Eine benannte Kopie der Wirbelsäule in ihrem jetzigen Zustand im Projekt aufbewahren (z. B. „vor Korrektur“)</translation>
    </message>
    <message>
        <source>Take Snapshot</source>
        <translation>Momentaufnahme anlegen</translation>
    </message>
    <message>
        <source>Name of the snapshot:</source>
        <translation>Name der Momentaufnahme:</translation>
    </message>
    <message>
        <source>Snapshot %1</source>
        <translation>Momentaufnahme %1</translation>
    </message>
    <message>
        <source>&amp;Restore Snapshot</source>
        <translation>Momentaufnahme wieder&amp;herstellen</translation>
    </message>
    <message>
        <source>(no snapshots)</source>
        <translation>(keine Momentaufnahmen)</translation>
    </message>
    <message>
        <source>A snapshot needs a name.</source>
        <translation>Eine Momentaufnahme braucht einen Namen.</translation>
    </message>
    <message>
        <source>Take snapshot &quot;%1&quot;</source>
        <translation>Momentaufnahme „%1“ anlegen</translation>
    </message>
    <message>
        <source>Snapshot &quot;%1&quot; taken.</source>
        <translation>Momentaufnahme „%1“ angelegt.</translation>
    </message>
    <message>
        <source>Restore snapshot &quot;%1&quot;</source>
        <translation>Momentaufnahme „%1“ wiederherstellen</translation>
    </message>
    <message>
        <source>Restore Snapshot</source>
        <translation>Momentaufnahme wiederherstellen</translation>
    </message>
    <message>
        <source>(no recent projects)</source>
        <translation>(keine zuletzt geöffneten Projekte)</translation>
    </message>
    <message>
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <source>&quot;%1&quot; no longer exists; it was removed from the recent projects.</source>
        <translation>„%1“ existiert nicht mehr; es wurde aus der Liste der zuletzt geöffneten Projekte entfernt.</translation>
    </message>
    <message>
        <source>Clear List</source>
        <translation>Liste leeren</translation>
    </message>
    <message>
        <source>Recover Unsaved Work</source>
        <translation>Ungespeicherte Arbeit wiederherstellen</translation>
    </message>
    <message>
        <source>SpineLab did not close normally. Unsaved changes to &quot;%1&quot; were kept from %2.

Recover them? (Recovered work opens as unsaved; the project file on disk is not changed until you save.)</source>
        <translation>SpineLab wurde nicht normal beendet. Ungespeicherte Änderungen an „%1“ wurden mit Stand %2 aufbewahrt.

Wiederherstellen? (Wiederhergestellte Arbeit öffnet sich als ungespeichert; die Projektdatei auf dem Datenträger bleibt unverändert, bis Sie speichern.)</translation>
    </message>
    <message>
        <source>Recover</source>
        <translation>Wiederherstellen</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>Verwerfen</translation>
    </message>
    <message>
        <source>Later</source>
        <translation>Später</translation>
    </message>
    <message>
        <source>Cannot Recover</source>
        <translation>Wiederherstellung nicht möglich</translation>
    </message>
    <message>
        <source>Recovered unsaved work of &quot;%1&quot;. Save it to keep it.</source>
        <translation>Ungespeicherte Arbeit von „%1“ wiederhergestellt. Speichern Sie sie, um sie zu behalten.</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Ergebnisse</translation>
    </message>
    <message>
        <source>The spine changed: solve again for its results.</source>
        <translation>Die Wirbelsäule hat sich geändert: für ihre Ergebnisse erneut lösen.</translation>
    </message>
    <message>
        <source>Drag force %1</source>
        <translation>Kraft %1 ziehen</translation>
    </message>
    <message>
        <source>Force %1: %2 N (X %3, Y %4, Z %5)</source>
        <translation>Kraft %1: %2 N (X %3, Y %4, Z %5)</translation>
    </message>
    <message>
        <source>Click on the vertebra where force %1 acts (a click beside the spine cancels).</source>
        <translation>Den Wirbel anklicken, an dem Kraft %1 angreift (ein Klick neben die Wirbelsäule bricht ab).</translation>
    </message>
    <message>
        <source>Point picking cancelled.</source>
        <translation>Punktauswahl abgebrochen.</translation>
    </message>
    <message>
        <source>Force %1 now acts on the surface of %2.</source>
        <translation>Kraft %1 greift jetzt an der Oberfläche von %2 an.</translation>
    </message>
    <message>
        <source>Some radiographs of the project could not be loaded (see the Radiographs panel); their marks are kept.</source>
        <translation>Einige Röntgenbilder des Projekts konnten nicht geladen werden (siehe Bereich „Röntgenbilder“); ihre Markierungen bleiben erhalten.</translation>
    </message>
    <message>
        <source>Scanned Surfaces Not Shown</source>
        <translation>Gescannte Oberflächen nicht angezeigt</translation>
    </message>
    <message>
        <source>%1 (not shown: the file is missing or changed; the template is drawn)</source>
        <translation>%1 (nicht angezeigt: Die Datei fehlt oder wurde geändert; die Vorlage wird dargestellt)</translation>
    </message>
    <message>
        <source>Material &amp;Parameters…</source>
        <translation>&amp;Materialparameter…</translation>
    </message>
    <message>
        <source>Show the disc and ligament stiffnesses every solve of this project uses</source>
        <translation>Die Steifigkeiten der Bandscheiben und Bänder zeigen, die jede Lösung dieses Projekts verwendet</translation>
    </message>
    <message>
        <source>Use the data files&apos; material parameters</source>
        <translation>Materialparameter der Datendateien übernehmen</translation>
    </message>
    <message>
        <source>Material Parameters</source>
        <translation>Materialparameter</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Finding your way in SpineLab&lt;/h2&gt;&lt;p&gt;The 3D view shows the patient&apos;s spine from C1 to the pelvis. Bones are coloured by region: cervical &lt;i&gt;pale ivory&lt;/i&gt;, thoracic &lt;i&gt;warm beige&lt;/i&gt;, lumbar &lt;i&gt;sand&lt;/i&gt;, sacrum and pelvis &lt;i&gt;ochre&lt;/i&gt;; intervertebral discs are &lt;i&gt;light blue&lt;/i&gt;; the selected structure is &lt;i&gt;orange&lt;/i&gt;.&lt;/p&gt;&lt;h3&gt;Moving the view&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Rotate&lt;/b&gt;: drag with the left mouse button.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Pan&lt;/b&gt;: drag with the middle button, or Shift + left button.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Zoom&lt;/b&gt;: turn the mouse wheel, or drag with the right button.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Standard views&lt;/b&gt;: Ctrl+1 anterior, Ctrl+2 posterior, Ctrl+3 left lateral, Ctrl+4 right lateral, Ctrl+5 superior. Ctrl+0 fits the whole spine again.&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;The small axes in the corner show the patient&apos;s directions: &lt;b&gt;A&lt;/b&gt; anterior, &lt;b&gt;S&lt;/b&gt; superior, &lt;b&gt;R&lt;/b&gt; the patient&apos;s right.&lt;/p&gt;&lt;h3&gt;Selecting a level&lt;/h3&gt;&lt;p&gt;Click a vertebra, the sacrum, the pelvis or a disc in the 3D view, or choose it in the &lt;b&gt;Model&lt;/b&gt; panel. The &lt;b&gt;Properties&lt;/b&gt; panel then lists its dimensions (mm and degrees) and the world coordinates of its landmarks (mm). Edit ▸ Copy Properties (Ctrl+C) puts them on the clipboard; Esc clears the selection.&lt;/p&gt;&lt;h3&gt;Landmarks&lt;/h3&gt;&lt;p&gt;View ▸ Show Landmarks (Ctrl+L) marks on every vertebra: &lt;b&gt;A&lt;/b&gt; the centre of the upper endplate (red), &lt;b&gt;B&lt;/b&gt; the centre of the lower endplate (blue), &lt;b&gt;C&lt;/b&gt; the left transverse process tip (green), &lt;b&gt;D&lt;/b&gt; the right transverse process tip (magenta), &lt;b&gt;E&lt;/b&gt; the spinous process tip (yellow).&lt;/p&gt;&lt;p&gt;View ▸ Show Level Names (Ctrl+Shift+L) labels the levels beside the spine.&lt;/p&gt;&lt;h3&gt;Coordinates&lt;/h3&gt;&lt;p&gt;World coordinates follow the ISB convention: X anterior, Y superior, Z to the patient&apos;s right, origin at the centre of the hip axis (midway between the femoral heads). Lengths are shown in millimetres, angles in degrees.&lt;/p&gt;&lt;h3&gt;Screenshots&lt;/h3&gt;&lt;p&gt;File ▸ Save Screenshot (Ctrl+Shift+S) writes the 3D view as a PNG image. From a terminal: &lt;tt&gt;spinelab --screenshot spine.png --view left&lt;/tt&gt;.&lt;/p&gt;&lt;h3&gt;Projects&lt;/h3&gt;&lt;p&gt;A project (&lt;tt&gt;.spinelab&lt;/tt&gt;) holds the patient&apos;s spine, the load cases with their boundary conditions and loads, snapshots and references to offline results. File ▸ New starts from the default template with the example load cases; File ▸ Open Recent lists the last projects. Older spine files (&lt;tt&gt;.json&lt;/tt&gt;) open as converted projects: saving asks for a new name, so the old file stays as it was. Every change can be undone (Edit ▸ Undo, Ctrl+Z; the Undo History panel lists them). Unsaved work is autosaved every few minutes; after a crash SpineLab offers to recover it at the next start.&lt;/p&gt;&lt;h3&gt;Radiographs&lt;/h3&gt;&lt;p&gt;File ▸ Load AP Radiograph / Load Lateral Radiograph opens the Radiographs panel (PNG, JPEG, TIFF or DICOM). A DICOM file carries its pixel size; otherwise choose Calibrate, type the marker&apos;s length and click both ends of the marker. Choose Mark endplates and click the two corners of each endplate in the order the panel asks; clicks snap to the nearest bone edge. The Cobb angles are drawn on the films and listed. Fit Spine fits the template to both films; Apply to Patient makes the fit the patient&apos;s spine (one undoable change).&lt;/p&gt;&lt;h3&gt;Scanned vertebrae&lt;/h3&gt;&lt;p&gt;File ▸ Import Scanned Vertebra reads a surface (STL, OBJ, PLY, OFF, …) for one level: Read shows the units found from its size and what was repaired, Register places it onto the template vertebra and lists the dimensions its landmarks give, Apply sets them and draws the scan instead of the template (its label reads &quot;(scan)&quot;). The project refers to the file: if it is moved or changed, opening the project says so and draws the template, keeping the reference. File ▸ Use Template Surface (level selected) goes back to the template mesh. File ▸ Export Surfaces writes every vertebra (scans included) and disc as STL files in millimetres, for solid meshing or CAD.&lt;/p&gt;&lt;h3&gt;Load cases&lt;/h3&gt;&lt;p&gt;The Load Cases panel lists the project&apos;s cases (New, Duplicate, Remove, and Examples: the chapter&apos;s 40 N push on T1, the prone press on T12 and the force sweep on T1). For the selected case:&lt;/p&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Boundary Conditions&lt;/b&gt;: one row per vertebra of the model, one column per degree of freedom (X, Y, Z in mm; RX, RY, RZ in degrees; world axes). Tick a cell to fix it, double-click it to prescribe a value. Presets: pelvis fixed (6 DOF), T1 held in the horizontal plane (prone), seated (pelvis on the seat; pelvic tilt free), free. Constraints are drawn on the vertebrae in the 3D view.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Loads&lt;/b&gt;: Add Force / Add Moment put a load on the selected vertebra; type its components (N, N m) in the table, choose the point (body centre or landmark A–E), or drag the tail of the selected force arrow in the 3D view. A follower load compresses the spine along its curve. Gravity is a check box.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Checks&lt;/b&gt;: what must be fixed before solving (an under-constrained spine with its free motion named, a contradictory constraint, an unknown level).&lt;/li&gt;&lt;/ul&gt;&lt;h3&gt;Solving and results&lt;/h3&gt;&lt;p&gt;Analysis ▸ Solve Load Case (F5) runs the solve in the background: the progress bar in the status bar shows the steps, Cancel Solve (Ctrl+.) stops it. The Results panel then shows the deformed spine over the initial one (magnification, ghost, colour by displacement), tables of the vertebrae&apos;s translations and rotations, disc forces and moments and the reactions, and plots of translation versus force and of the disc axial force per level; tables export as CSV, plots as PNG or SVG. From a terminal: &lt;tt&gt;spinelab-cli run PROJECT --case NAME&lt;/tt&gt;.&lt;/p&gt;&lt;p&gt;Analysis ▸ Material Parameters shows the disc and ligament stiffnesses and the model constants every solve of the project uses. They are saved with the project (with the data files they were read from), so its results can be reproduced; Use the Data Files&apos; Values takes the current data files&apos; values instead (one undoable change).&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Orientierung in SpineLab&lt;/h2&gt;&lt;p&gt;Die 3D-Ansicht zeigt die Wirbelsäule des Patienten von C1 bis zum Becken. Knochen sind nach Region gefärbt: Halswirbelsäule &lt;i&gt;blasses Elfenbein&lt;/i&gt;, Brustwirbelsäule &lt;i&gt;warmes Beige&lt;/i&gt;, Lendenwirbelsäule &lt;i&gt;Sand&lt;/i&gt;, Kreuzbein und Becken &lt;i&gt;Ocker&lt;/i&gt;; Bandscheiben sind &lt;i&gt;hellblau&lt;/i&gt;; die ausgewählte Struktur ist &lt;i&gt;orange&lt;/i&gt;.&lt;/p&gt;&lt;h3&gt;Ansicht bewegen&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Drehen&lt;/b&gt;: mit der linken Maustaste ziehen.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Verschieben&lt;/b&gt;: mit der mittleren Taste oder Umschalt + linker Taste ziehen.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Zoomen&lt;/b&gt;: Mausrad drehen oder mit der rechten Taste ziehen.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Standardansichten&lt;/b&gt;: Strg+1 anterior, Strg+2 posterior, Strg+3 links lateral, Strg+4 rechts lateral, Strg+5 kranial. Strg+0 passt die ganze Wirbelsäule wieder ein.&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;Die kleinen Achsen in der Ecke zeigen die Richtungen des Patienten: &lt;b&gt;A&lt;/b&gt; anterior, &lt;b&gt;K&lt;/b&gt; kranial (superior), &lt;b&gt;R&lt;/b&gt; die rechte Seite des Patienten.&lt;/p&gt;&lt;h3&gt;Ein Segment auswählen&lt;/h3&gt;&lt;p&gt;Klicken Sie in der 3D-Ansicht einen Wirbel, das Kreuzbein, das Becken oder eine Bandscheibe an, oder wählen Sie sie im Bereich &lt;b&gt;Modell&lt;/b&gt;. Der Bereich &lt;b&gt;Eigenschaften&lt;/b&gt; listet dann die Abmessungen (mm und Grad) und die Weltkoordinaten der Landmarken (mm). Bearbeiten ▸ Eigenschaften kopieren (Strg+C) legt sie in die Zwischenablage; Esc hebt die Auswahl auf.&lt;/p&gt;&lt;h3&gt;Landmarken&lt;/h3&gt;&lt;p&gt;Ansicht ▸ Landmarken zeigen (Strg+L) markiert an jedem Wirbel: &lt;b&gt;A&lt;/b&gt; die Mitte der oberen Deckplatte (rot), &lt;b&gt;B&lt;/b&gt; die Mitte der unteren Deckplatte (blau), &lt;b&gt;C&lt;/b&gt; die Spitze des linken Querfortsatzes (grün), &lt;b&gt;D&lt;/b&gt; die Spitze des rechten Querfortsatzes (magenta), &lt;b&gt;E&lt;/b&gt; die Spitze des Dornfortsatzes (gelb).&lt;/p&gt;&lt;p&gt;Ansicht ▸ Segmentnamen zeigen (Strg+Umschalt+L) beschriftet die Segmente neben der Wirbelsäule.&lt;/p&gt;&lt;h3&gt;Koordinaten&lt;/h3&gt;&lt;p&gt;Weltkoordinaten folgen der ISB-Konvention: X anterior, Y kranial, Z zur rechten Seite des Patienten, Ursprung in der Mitte der Hüftachse (zwischen den Hüftköpfen). Längen werden in Millimetern, Winkel in Grad angezeigt.&lt;/p&gt;&lt;h3&gt;Bildschirmfotos&lt;/h3&gt;&lt;p&gt;Datei ▸ Bildschirmfoto speichern (Strg+Umschalt+S) schreibt die 3D-Ansicht als PNG-Bild. Im Terminal: &lt;tt&gt;spinelab --screenshot spine.png --view left&lt;/tt&gt;.&lt;/p&gt;&lt;h3&gt;Projekte&lt;/h3&gt;&lt;p&gt;Ein Projekt (&lt;tt&gt;.spinelab&lt;/tt&gt;) enthält die Wirbelsäule des Patienten, die Lastfälle mit ihren Randbedingungen und Lasten, Momentaufnahmen und Verweise auf Offline-Ergebnisse. Datei ▸ Neu beginnt mit der Standardvorlage und den Beispiel-Lastfällen; Datei ▸ Zuletzt geöffnet listet die letzten Projekte. Ältere Wirbelsäulendateien (&lt;tt&gt;.json&lt;/tt&gt;) öffnen sich als umgewandelte Projekte: Beim Speichern wird nach einem neuen Namen gefragt, sodass die alte Datei unverändert bleibt. Jede Änderung kann rückgängig gemacht werden (Bearbeiten ▸ Rückgängig, Strg+Z; der Bereich Rückgängig-Verlauf listet sie auf). Ungespeicherte Arbeit wird alle paar Minuten automatisch gesichert; nach einem Absturz bietet SpineLab beim nächsten Start an, sie wiederherzustellen.&lt;/p&gt;&lt;h3&gt;Röntgenbilder&lt;/h3&gt;&lt;p&gt;Datei ▸ Röntgenbild a.-p. laden / Seitliches Röntgenbild laden öffnet den Bereich Röntgenbilder (PNG, JPEG, TIFF oder DICOM). Eine DICOM-Datei enthält ihre Pixelgröße; andernfalls „Kalibrieren“ wählen, die Länge des Markers eingeben und beide Enden des Markers anklicken. „Deckplatten markieren“ wählen und die beiden Ecken jeder Deckplatte in der Reihenfolge anklicken, die der Bereich vorgibt; Klicks rasten an der nächstgelegenen Knochenkante ein. Die Cobb-Winkel werden auf den Aufnahmen eingezeichnet und aufgelistet. „Wirbelsäule anpassen“ passt die Vorlage an beide Aufnahmen an; „Auf Patienten übernehmen“ macht die angepasste Wirbelsäule zur Wirbelsäule des Patienten (eine rückgängig machbare Änderung).&lt;/p&gt;&lt;h3&gt;Gescannte Wirbel&lt;/h3&gt;&lt;p&gt;Datei ▸ Gescannten Wirbel importieren liest eine Oberfläche (STL, OBJ, PLY, OFF, …) für ein Segment ein: „Einlesen und prüfen“ zeigt die aus der Größe erkannten Einheiten und was repariert wurde, „Auf Segment registrieren“ legt die Oberfläche passgenau auf den Wirbel der Vorlage und listet die Maße, die sich aus ihren Landmarken ergeben, „Auf Segment übernehmen“ setzt diese Maße und stellt den Scan statt der Vorlage dar (seine Beschriftung lautet „(Scan)“). Das Projekt verweist auf die Datei: Wird sie verschoben oder geändert, meldet SpineLab dies beim Öffnen des Projekts und stellt die Vorlage dar; der Verweis bleibt erhalten. Datei ▸ Vorlagenoberfläche verwenden (bei ausgewähltem Segment) kehrt zum Oberflächennetz der Vorlage zurück. Datei ▸ Oberflächen exportieren schreibt jeden Wirbel (einschließlich Scans) und jede Bandscheibe als STL-Datei in Millimetern, für die Volumenvernetzung oder CAD.&lt;/p&gt;&lt;h3&gt;Lastfälle&lt;/h3&gt;&lt;p&gt;Der Bereich Lastfälle listet die Lastfälle des Projekts (Neu, Duplizieren, Entfernen und Beispiele: der Schub von 40 N auf T1 aus dem Kapitel, der Druck auf T12 in Bauchlage und der Kraftdurchlauf auf T1). Für den ausgewählten Lastfall:&lt;/p&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Randbedingungen&lt;/b&gt;: eine Zeile je Wirbel des Modells, eine Spalte je Freiheitsgrad (X, Y, Z in mm; RX, RY, RZ in Grad; Weltachsen). Eine Zelle ankreuzen, um sie zu fixieren, doppelklicken, um einen Wert vorzugeben. Voreinstellungen: Becken fixiert (6 Freiheitsgrade), T1 in der Horizontalebene gehalten (Bauchlage), sitzend (Becken auf dem Sitz; Beckenkippung frei), frei. Randbedingungen werden in der 3D-Ansicht an den Wirbeln dargestellt.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Lasten&lt;/b&gt;: Kraft hinzufügen / Moment hinzufügen setzen eine Last auf den ausgewählten Wirbel; ihre Komponenten (N, N m) in die Tabelle eingeben, den Angriffspunkt wählen (Wirbelkörpermitte oder Landmarke A–E) oder das Ende des ausgewählten Kraftpfeils in der 3D-Ansicht ziehen. Eine Folgelast (follower load) komprimiert die Wirbelsäule entlang ihrer Krümmung. Die Schwerkraft wird mit einem Kontrollkästchen zugeschaltet.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Prüfungen&lt;/b&gt;: was vor dem Lösen behoben werden muss (eine unzureichend gelagerte Wirbelsäule mit Angabe ihrer freien Bewegung, eine widersprüchliche Randbedingung, ein unbekanntes Segment).&lt;/li&gt;&lt;/ul&gt;&lt;h3&gt;Lösen und Ergebnisse&lt;/h3&gt;&lt;p&gt;Analyse ▸ Lastfall lösen (F5) führt die Berechnung im Hintergrund aus: Der Fortschrittsbalken in der Statusleiste zeigt die Schritte, Berechnung abbrechen (Strg+.) hält sie an. Der Bereich Ergebnisse zeigt dann die verformte Wirbelsäule über dem Ausgangszustand (Überhöhung, Ausgangszustand einblenden, Einfärbung nach Verschiebung), Tabellen der Translationen und Rotationen der Wirbel, der Kräfte und Momente in den Bandscheiben und der Reaktionskräfte sowie Diagramme der Translation über der Kraft und der axialen Bandscheibenkraft je Segment; Tabellen werden als CSV exportiert, Diagramme als PNG oder SVG. Im Terminal: &lt;tt&gt;spinelab-cli run PROJECT --case NAME&lt;/tt&gt;.&lt;/p&gt;&lt;p&gt;Analyse ▸ Materialparameter zeigt die Steifigkeiten der Bandscheiben und Bänder und die Modellkonstanten, die jede Lösung des Projekts verwendet. Sie werden mit dem Projekt gespeichert (mit den Datendateien, aus denen sie gelesen wurden), sodass seine Ergebnisse reproduzierbar sind; „Werte der Datendateien übernehmen“ nimmt stattdessen die aktuellen Werte der Datendateien (eine rückgängig machbare Änderung).&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>spine::app::RadiographTools</name>
    <message>
        <source>Radiographs</source>
        <translation>Röntgenbilder</translation>
    </message>
    <message>
        <source>Load AP Radiograph…</source>
        <translation>Röntgenbild a.-p. laden…</translation>
    </message>
    <message>
        <source>Load a coronal (AP or PA) radiograph: PNG, JPEG, TIFF or DICOM</source>
        <translation>Ein koronales Röntgenbild (a.-p. oder p.-a.) laden: PNG, JPEG, TIFF oder DICOM</translation>
    </message>
    <message>
        <source>Load Lateral Radiograph…</source>
        <translation>Seitliches Röntgenbild laden…</translation>
    </message>
    <message>
        <source>Load a sagittal (lateral) radiograph</source>
        <translation>Ein sagittales (seitliches) Röntgenbild laden</translation>
    </message>
    <message>
        <source>Import Scanned Vertebra…</source>
        <translation>Gescannten Wirbel importieren…</translation>
    </message>
    <message>
        <source>Register a scanned vertebra surface (STL, OBJ, PLY, OFF, …) onto a level and take its landmarks</source>
        <translation>Eine gescannte Wirbeloberfläche (STL, OBJ, PLY, OFF, …) auf ein Segment registrieren und ihre Landmarken übernehmen</translation>
    </message>
    <message>
        <source>Use Template Surface</source>
        <translation>Vorlagenoberfläche verwenden</translation>
    </message>
    <message>
        <source>Draw the selected level with its template mesh again instead of its scanned surface</source>
        <translation>Das ausgewählte Segment wieder mit dem Oberflächennetz der Vorlage statt mit seiner gescannten Oberfläche darstellen</translation>
    </message>
    <message>
        <source>Use Template Surface for %1</source>
        <translation>Vorlagenoberfläche für %1 verwenden</translation>
    </message>
    <message>
        <source>Select a level drawn with a scanned surface first.</source>
        <translation>Zuerst ein Segment auswählen, das mit einer gescannten Oberfläche dargestellt wird.</translation>
    </message>
    <message>
        <source>%1 is drawn with its template surface again (Edit ▸ Undo brings the scan back).</source>
        <translation>%1 wird wieder mit der Vorlagenoberfläche dargestellt (Bearbeiten ▸ Rückgängig stellt den Scan wieder her).</translation>
    </message>
    <message>
        <source>Export Surfaces…</source>
        <translation>Oberflächen exportieren…</translation>
    </message>
    <message>
        <source>Write the patient&apos;s vertebrae (scans included) and discs as STL files in millimetres, for solid meshing or CAD</source>
        <translation>Die Wirbel (einschließlich Scans) und Bandscheiben des Patienten als STL-Dateien in Millimetern schreiben, für die Volumenvernetzung oder CAD</translation>
    </message>
    <message>
        <source>%1 already exists.</source>
        <translation>%1 existiert bereits.</translation>
    </message>
    <message>
        <source>the scanned surface of %1 cannot be read (%2).</source>
        <translation>Die gescannte Oberfläche von %1 kann nicht gelesen werden (%2).</translation>
    </message>
    <message>
        <source>%1 cannot be written (%2).</source>
        <translation>%1 kann nicht geschrieben werden (%2).</translation>
    </message>
    <message>
        <source>Nothing was written: %1</source>
        <translation>Es wurde nichts geschrieben: %1</translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n surface file(s) to %1 (%2 from scans; surfaces.json lists them).</source>
        <translation>
            <numerusform>%n Oberflächendatei in %1 geschrieben (davon %2 aus Scans; surfaces.json listet sie auf).</numerusform>
            <numerusform>%n Oberflächendateien in %1 geschrieben (davon %2 aus Scans; surfaces.json listet sie auf).</numerusform>
        </translation>
    </message>
    <message>
        <source>Export Surfaces to Folder</source>
        <translation>Oberflächen in Ordner exportieren</translation>
    </message>
    <message>
        <source>Export Surfaces</source>
        <translation>Oberflächen exportieren</translation>
    </message>
    <message>
        <source>Replace Files</source>
        <translation>Dateien ersetzen</translation>
    </message>
    <message>
        <source>Write the Template Instead</source>
        <translation>Stattdessen die Vorlage schreiben</translation>
    </message>
</context>
<context>
    <name>spine::app::SpineDocument</name>
    <message>
        <source>The change &quot;%1&quot; was refused: %2</source>
        <translation>Die Änderung „%1“ wurde abgelehnt: %2</translation>
    </message>
    <message>
        <source>The default spine template could not be loaded: %1</source>
        <translation>Die Standardvorlage der Wirbelsäule konnte nicht geladen werden: %1</translation>
    </message>
    <message>
        <source>The file &quot;%1&quot; does not exist.</source>
        <translation>Die Datei „%1“ existiert nicht.</translation>
    </message>
    <message>
        <source>The file &quot;%1&quot; cannot be read.</source>
        <translation>Die Datei „%1“ kann nicht gelesen werden.</translation>
    </message>
    <message>
        <source>%1 (converted)</source>
        <translation>%1 (umgewandelt)</translation>
    </message>
    <message>
        <source>Untitled project</source>
        <translation>Unbenanntes Projekt</translation>
    </message>
    <message>
        <source>The change &quot;%1&quot; was refused: a load-case edit cannot change the spine.</source>
        <translation>Die Änderung „%1“ wurde abgelehnt: Eine Bearbeitung des Lastfalls kann die Wirbelsäule nicht ändern.</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is an older SpineLab document (%2). It was converted to a project; saving asks for a new file name, so the original file stays as it is.</source>
        <translation>„%1“ ist ein älteres SpineLab-Dokument (%2). Es wurde in ein Projekt umgewandelt; beim Speichern wird nach einem neuen Dateinamen gefragt, damit die Originaldatei unverändert bleibt.</translation>
    </message>
    <message>
        <source>&quot;%1&quot; could not be opened, and the file was left as it is: %2</source>
        <translation>„%1“ konnte nicht geöffnet werden; die Datei blieb unverändert: %2</translation>
    </message>
    <message>
        <source>The recovered project &quot;%1&quot; could not be read: %2</source>
        <translation>Das wiederhergestellte Projekt „%1“ konnte nicht gelesen werden: %2</translation>
    </message>
    <message>
        <source>The project has no file yet: use Save As.</source>
        <translation>Das Projekt hat noch keine Datei: „Speichern unter“ verwenden.</translation>
    </message>
    <message>
        <source>The project could not be saved to &quot;%1&quot;: %2</source>
        <translation>Das Projekt konnte nicht in „%1“ gespeichert werden: %2</translation>
    </message>
    <message>
        <source>the scanned surface is empty.</source>
        <translation>Die gescannte Oberfläche ist leer.</translation>
    </message>
    <message>
        <source>%1 is not a level of this spine.</source>
        <translation>%1 ist kein Segment dieser Wirbelsäule.</translation>
    </message>
    <message>
        <source>%1 has no scanned surface.</source>
        <translation>%1 hat keine gescannte Oberfläche.</translation>
    </message>
    <message>
        <source>Use template surface for %1</source>
        <translation>Vorlagenoberfläche für %1 verwenden</translation>
    </message>
    <message>
        <source>%1. The template surface of %2 is drawn instead; the project keeps the reference (import the scan again, or File ▸ Use Template Surface).</source>
        <translation>%1. Stattdessen wird die Vorlagenoberfläche von %2 dargestellt; das Projekt behält den Verweis auf den Scan (den Scan erneut importieren oder Datei ▸ Vorlagenoberfläche verwenden).</translation>
    </message>
    <message>
        <source>%1: the scanned surface &quot;%2&quot; is not there any more (moved or deleted)</source>
        <translation>%1: Die gescannte Oberfläche „%2“ ist nicht mehr vorhanden (verschoben oder gelöscht)</translation>
    </message>
    <message>
        <source>%1: the scanned surface &quot;%2&quot; has changed since it was registered</source>
        <translation>%1: Die gescannte Oberfläche „%2“ wurde seit der Registrierung geändert</translation>
    </message>
    <message>
        <source>%1: the scanned surface &quot;%2&quot; cannot be read (%3)</source>
        <translation>%1: Die gescannte Oberfläche „%2“ kann nicht gelesen werden (%3)</translation>
    </message>
</context>
<context>
    <name>spine::widgets</name>
    <message>
        <source>The Qt platform &quot;%1&quot; cannot show OpenGL views. Run SpineLab on a desktop, or on a server under a virtual display: xvfb-run -a -s &quot;-screen 0 1600x1000x24&quot; spinelab ...</source>
        <translation>Die Qt-Plattform „%1“ kann keine OpenGL-Ansichten zeigen. Starten Sie SpineLab auf einem Desktop oder auf einem Server mit virtueller Anzeige: xvfb-run -a -s &quot;-screen 0 1600x1000x24&quot; spinelab ...</translation>
    </message>
    <message>
        <source>No OpenGL context could be created (Qt platform &quot;%1&quot;). SpineLab needs OpenGL %2.%3 or newer.</source>
        <translation>Es konnte kein OpenGL-Kontext erzeugt werden (Qt-Plattform „%1“). SpineLab benötigt OpenGL %2.%3 oder neuer.</translation>
    </message>
    <message>
        <source>SpineLab needs OpenGL %1.%2 or newer, but this display offers OpenGL %3.%4.</source>
        <translation>SpineLab benötigt OpenGL %1.%2 oder neuer, diese Anzeige bietet aber OpenGL %3.%4.</translation>
    </message>
    <message>
        <source>An OpenGL context was created but could not be made current.</source>
        <translation>Ein OpenGL-Kontext wurde erzeugt, konnte aber nicht aktiviert werden.</translation>
    </message>
    <message>
        <source>Anterior view</source>
        <translation>Ansicht von anterior</translation>
    </message>
    <message>
        <source>Posterior view</source>
        <translation>Ansicht von posterior</translation>
    </message>
    <message>
        <source>Left lateral view</source>
        <translation>Seitenansicht von links</translation>
    </message>
    <message>
        <source>Right lateral view</source>
        <translation>Seitenansicht von rechts</translation>
    </message>
    <message>
        <source>Superior view</source>
        <translation>Ansicht von kranial</translation>
    </message>
</context>
<context>
    <name>spine::widgets::BoundaryConditionModel</name>
    <message>
        <source>fixed</source>
        <translation>fixiert</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>%1 %2 is free. Tick to fix it; type a value to prescribe a %3.</source>
        <translation>%1 %2 ist frei. Zum Fixieren ankreuzen; einen Wert eingeben, um eine %3 vorzugeben.</translation>
    </message>
    <message>
        <source>rotation (degrees)</source>
        <translation>Rotation (Grad)</translation>
    </message>
    <message>
        <source>displacement (mm)</source>
        <translation>Verschiebung (mm)</translation>
    </message>
    <message>
        <source>%1 %2 is fixed at %3 %4.</source>
        <translation>%1 %2 ist auf %3 %4 fixiert.</translation>
    </message>
    <message>
        <source>degrees</source>
        <translation>Grad</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>Fix %1</source>
        <translation>%1 fixieren</translation>
    </message>
    <message>
        <source>Free %1</source>
        <translation>%1 freigeben</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a number.</source>
        <translation>%1: „%2“ ist keine Zahl.</translation>
    </message>
    <message>
        <source>%1: a prescribed rotation of %2° is beyond what the beam model represents (at most 90°).</source>
        <translation>%1: Eine vorgegebene Rotation von %2° übersteigt, was das Balkenmodell abbilden kann (höchstens 90°).</translation>
    </message>
    <message>
        <source>%1: a prescribed displacement of %2 mm is larger than the spine itself allows (at most 200 mm).</source>
        <translation>%1: Eine vorgegebene Verschiebung von %2 mm ist größer, als die Wirbelsäule selbst zulässt (höchstens 200 mm).</translation>
    </message>
    <message>
        <source>Prescribe %1</source>
        <translation>%1 vorgeben</translation>
    </message>
    <message>
        <source>X (mm)</source>
        <translation>X (mm)</translation>
    </message>
    <message>
        <source>Y (mm)</source>
        <translation>Y (mm)</translation>
    </message>
    <message>
        <source>Z (mm)</source>
        <translation>Z (mm)</translation>
    </message>
    <message>
        <source>RX (°)</source>
        <translation>RX (°)</translation>
    </message>
    <message>
        <source>RY (°)</source>
        <translation>RY (°)</translation>
    </message>
    <message>
        <source>RZ (°)</source>
        <translation>RZ (°)</translation>
    </message>
    <message>
        <source>Translation along X (anterior)</source>
        <translation>Translation entlang X (anterior)</translation>
    </message>
    <message>
        <source>Translation along Y (superior)</source>
        <translation>Translation entlang Y (kranial)</translation>
    </message>
    <message>
        <source>Translation along Z (right)</source>
        <translation>Translation entlang Z (rechts)</translation>
    </message>
    <message>
        <source>Rotation about X (lateral bending)</source>
        <translation>Rotation um X (Seitneigung)</translation>
    </message>
    <message>
        <source>Rotation about Y (axial rotation)</source>
        <translation>Rotation um Y (axiale Rotation)</translation>
    </message>
    <message>
        <source>Rotation about Z (flexion-extension)</source>
        <translation>Rotation um Z (Flexion-Extension)</translation>
    </message>
</context>
<context>
    <name>spine::widgets::CasePanel</name>
    <message>
        <source>The project&apos;s load cases. The selected one is edited below and solved with Analysis ▸ Solve (F5).</source>
        <translation>Die Lastfälle des Projekts. Der ausgewählte wird unten bearbeitet und mit Analyse ▸ Lastfall lösen (F5) gelöst.</translation>
    </message>
    <message>
        <source>New</source>
        <translation>Neu</translation>
    </message>
    <message>
        <source>A new load case with the pelvis fixed and no loads</source>
        <translation>Ein neuer Lastfall mit fixiertem Becken und ohne Lasten</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>Duplizieren</translation>
    </message>
    <message>
        <source>A copy of the selected load case</source>
        <translation>Eine Kopie des ausgewählten Lastfalls</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Removes the selected load case</source>
        <translation>Entfernt den ausgewählten Lastfall</translation>
    </message>
    <message>
        <source>Examples</source>
        <translation>Beispiele</translation>
    </message>
    <message>
        <source>Adds one of the load cases shipped with SpineLab (from the chapter)</source>
        <translation>Fügt einen der mit SpineLab gelieferten Lastfälle hinzu (aus dem Kapitel)</translation>
    </message>
    <message>
        <source>The shipped load cases could not be read: %1</source>
        <translation>Die mitgelieferten Lastfälle konnten nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Name:</translation>
    </message>
    <message>
        <source>Static (load steps)</source>
        <translation>Statisch (Lastschritte)</translation>
    </message>
    <message>
        <source>Dynamic, implicit</source>
        <translation>Dynamisch, implizit</translation>
    </message>
    <message>
        <source>Dynamic, explicit</source>
        <translation>Dynamisch, explizit</translation>
    </message>
    <message>
        <source>Steps:</source>
        <translation>Schritte:</translation>
    </message>
    <message>
        <source>Static analysis: the loads are applied in this many equal steps; each step is one result frame (a force sweep).</source>
        <translation>Statische Analyse: Die Lasten werden in dieser Anzahl gleicher Schritte aufgebracht; jeder Schritt ergibt einen Ergebnisschritt (ein Kraftdurchlauf).</translation>
    </message>
    <message>
        <source>Analysis:</source>
        <translation>Analyse:</translation>
    </message>
    <message>
        <source>The most cranial vertebra of the beam model; the model runs from it down to the pelvis.</source>
        <translation>Der am weitesten kranial gelegene Wirbel des Balkenmodells; das Modell reicht von ihm bis zum Becken.</translation>
    </message>
    <message>
        <source>Gravity</source>
        <translation>Schwerkraft</translation>
    </message>
    <message>
        <source>The weight of each segment (9.81 m/s² downwards) acts on the vertebrae.</source>
        <translation>Das Gewicht jedes Segments (9,81 m/s² nach unten) wirkt auf die Wirbel.</translation>
    </message>
    <message>
        <source>Model from:</source>
        <translation>Modell ab:</translation>
    </message>
    <message>
        <source>Pelvis fixed (6 DOF)</source>
        <translation>Becken fixiert (6 Freiheitsgrade)</translation>
    </message>
    <message>
        <source>T1 constrained in the horizontal plane (prone)</source>
        <translation>T1 in der Horizontalebene gehalten (Bauchlage)</translation>
    </message>
    <message>
        <source>Seated: pelvis on seat</source>
        <translation>Sitzend: Becken auf dem Sitz</translation>
    </message>
    <message>
        <source>Free (no constraints)</source>
        <translation>Frei (keine Randbedingungen)</translation>
    </message>
    <message>
        <source>The seat holds the pelvis up, friction holds it in X and Z, the ischial tuberosities hold lateral tilt and axial rotation; pelvic tilt (RZ) stays free: add a backrest or fix RZ.</source>
        <translation>Der Sitz trägt das Becken, die Reibung hält es in X und Z, die Sitzbeinhöcker halten seitliche Neigung und axiale Rotation; die Beckenkippung (RZ) bleibt frei: eine Rückenlehne hinzufügen oder RZ fixieren.</translation>
    </message>
    <message>
        <source>Preset:</source>
        <translation>Voreinstellung:</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Anwenden</translation>
    </message>
    <message>
        <source>Tick a cell to fix that DOF of the vertebra; double-click to prescribe a displacement (mm) or rotation (°). World axes: X anterior, Y superior, Z right.</source>
        <translation>Eine Zelle ankreuzen, um diesen Freiheitsgrad des Wirbels zu fixieren; doppelklicken, um eine Verschiebung (mm) oder Rotation (°) vorzugeben. Weltachsen: X anterior, Y kranial, Z rechts.</translation>
    </message>
    <message>
        <source>Boundary Conditions</source>
        <translation>Randbedingungen</translation>
    </message>
    <message>
        <source>Add Force</source>
        <translation>Kraft hinzufügen</translation>
    </message>
    <message>
        <source>A force on the selected vertebra (or T1)</source>
        <translation>Eine Kraft auf den ausgewählten Wirbel (oder T1)</translation>
    </message>
    <message>
        <source>Add Moment</source>
        <translation>Moment hinzufügen</translation>
    </message>
    <message>
        <source>Add Follower Load</source>
        <translation>Folgelast hinzufügen</translation>
    </message>
    <message>
        <source>Forces in N, moments in N m, world axes. In the 3D view, drag the tail of the selected force arrow to change it.</source>
        <translation>Kräfte in N, Momente in N m, Weltachsen. In der 3D-Ansicht das Ende des ausgewählten Kraftpfeils ziehen, um ihn zu ändern.</translation>
    </message>
    <message>
        <source>Loads</source>
        <translation>Lasten</translation>
    </message>
    <message>
        <source>Checks</source>
        <translation>Prüfungen</translation>
    </message>
    <message>
        <source>Solve</source>
        <translation>Lösen</translation>
    </message>
    <message>
        <source>Solves the selected load case (F5)</source>
        <translation>Löst den ausgewählten Lastfall (F5)</translation>
    </message>
    <message>
        <source>Load case %1</source>
        <translation>Lastfall %1</translation>
    </message>
    <message>
        <source>No load case: add one with New or Examples.</source>
        <translation>Kein Lastfall: mit „Neu“ oder „Beispiele“ einen hinzufügen.</translation>
    </message>
    <message>
        <source>The load case is complete: it can be solved.</source>
        <translation>Der Lastfall ist vollständig: Er kann gelöst werden.</translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s); the load case can be solved.</source>
        <translation>
            <numerusform>%n Warnung; der Lastfall kann gelöst werden.</numerusform>
            <numerusform>%n Warnungen; der Lastfall kann gelöst werden.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n problem(s) to fix before solving:</source>
        <translation>
            <numerusform>%n Problem muss vor dem Lösen behoben werden:</numerusform>
            <numerusform>%n Probleme müssen vor dem Lösen behoben werden:</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>(and %n warning(s))</source>
        <translation>
            <numerusform>(und %n Warnung)</numerusform>
            <numerusform>(und %n Warnungen)</numerusform>
        </translation>
    </message>
    <message>
        <source>Checks (%1)</source>
        <translation>Prüfungen (%1)</translation>
    </message>
    <message>
        <source>Fix the problems listed under Checks first</source>
        <translation>Zuerst die unter „Prüfungen“ aufgeführten Probleme beheben</translation>
    </message>
    <message>
        <source>Apply preset &quot;%1&quot;</source>
        <translation>Voreinstellung „%1“ anwenden</translation>
    </message>
    <message>
        <source>Add force</source>
        <translation>Kraft hinzufügen</translation>
    </message>
    <message>
        <source>Add moment</source>
        <translation>Moment hinzufügen</translation>
    </message>
    <message>
        <source>Add follower load</source>
        <translation>Folgelast hinzufügen</translation>
    </message>
    <message>
        <source>Remove load %1</source>
        <translation>Last %1 entfernen</translation>
    </message>
    <message>
        <source>Add load case &quot;%1&quot;</source>
        <translation>Lastfall „%1“ hinzufügen</translation>
    </message>
    <message>
        <source>%1 (copy)</source>
        <translation>%1 (Kopie)</translation>
    </message>
    <message>
        <source>Remove load case &quot;%1&quot;</source>
        <translation>Lastfall „%1“ entfernen</translation>
    </message>
    <message>
        <source>A load case needs a name.</source>
        <translation>Ein Lastfall braucht einen Namen.</translation>
    </message>
    <message>
        <source>Rename load case to &quot;%1&quot;</source>
        <translation>Lastfall in „%1“ umbenennen</translation>
    </message>
    <message>
        <source>Change analysis</source>
        <translation>Analyse ändern</translation>
    </message>
    <message numerus="yes">
        <source>Set %n load step(s)</source>
        <translation>
            <numerusform>%n Lastschritt einstellen</numerusform>
            <numerusform>%n Lastschritte einstellen</numerusform>
        </translation>
    </message>
    <message>
        <source>Model from %1 to the pelvis</source>
        <translation>Modell von %1 bis zum Becken</translation>
    </message>
    <message>
        <source>Gravity on</source>
        <translation>Schwerkraft ein</translation>
    </message>
    <message>
        <source>Gravity off</source>
        <translation>Schwerkraft aus</translation>
    </message>
    <message>
        <source>Pick Point</source>
        <translation>Punkt wählen</translation>
    </message>
    <message>
        <source>Then click on a vertebra in the 3D view: the selected force acts at that point of its surface</source>
        <translation>Danach einen Wirbel in der 3D-Ansicht anklicken: Die ausgewählte Kraft greift an diesem Punkt seiner Oberfläche an</translation>
    </message>
    <message>
        <source>%1 is not in the beam model of this load case (it starts at %2): pick a vertebra of the model.</source>
        <translation>%1 gehört nicht zum Balkenmodell dieses Lastfalls (es beginnt bei %2): einen Wirbel des Modells wählen.</translation>
    </message>
    <message>
        <source>Put load %1 on the surface of %2</source>
        <translation>Last %1 auf die Oberfläche von %2 setzen</translation>
    </message>
</context>
<context>
    <name>spine::widgets::ClinicalMeasuresView</name>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>right</source>
        <translation>rechts</translation>
    </message>
    <message>
        <source>left</source>
        <translation>links</translation>
    </message>
    <message>
        <source>Measure</source>
        <translation>Messgröße</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Measures unavailable</source>
        <translation>Messwerte nicht verfügbar</translation>
    </message>
    <message>
        <source>Sagittal (Cobb angles)</source>
        <translation>Sagittal (Cobb-Winkel)</translation>
    </message>
    <message>
        <source>C2 lower to C7 lower endplate</source>
        <translation>Untere Deckplatte C2 bis untere Deckplatte C7</translation>
    </message>
    <message>
        <source>Thoracic kyphosis T1–T12</source>
        <translation>Thorakale Kyphose T1–T12</translation>
    </message>
    <message>
        <source>T1 upper to T12 lower endplate</source>
        <translation>Obere Deckplatte T1 bis untere Deckplatte T12</translation>
    </message>
    <message>
        <source>Kyphosis T2–T5</source>
        <translation>Kyphose T2–T5</translation>
    </message>
    <message>
        <source>Kyphosis T5–T12</source>
        <translation>Kyphose T5–T12</translation>
    </message>
    <message>
        <source>Thoracolumbar T10–L2</source>
        <translation>Thorakolumbal T10–L2</translation>
    </message>
    <message>
        <source>Lumbar lordosis T12–S1</source>
        <translation>Lumbale Lordose T12–S1</translation>
    </message>
    <message>
        <source>T12 lower to S1 upper endplate</source>
        <translation>Untere Deckplatte T12 bis obere Deckplatte S1</translation>
    </message>
    <message>
        <source>Sacral slope</source>
        <translation>Sakrale Neigung (Sacral Slope)</translation>
    </message>
    <message>
        <source>Pelvic tilt</source>
        <translation>Beckenkippung (Pelvic Tilt)</translation>
    </message>
    <message>
        <source>Pelvic incidence</source>
        <translation>Beckeninzidenz (Pelvic Incidence)</translation>
    </message>
    <message>
        <source>Sagittal vertical axis (C7–S1)</source>
        <translation>Sagittale vertikale Achse (C7–S1)</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>Coronal curves (end vertebrae = most tilted)</source>
        <translation>Koronale Krümmungen (Endwirbel = am stärksten geneigt)</translation>
    </message>
    <message>
        <source>Curves</source>
        <translation>Krümmungen</translation>
    </message>
    <message>
        <source>none of 5° or more</source>
        <translation>keine ab 5°</translation>
    </message>
    <message>
        <source>%1–%2 (apex %3)</source>
        <translation>%1–%2 (Scheitel %3)</translation>
    </message>
    <message>
        <source>Cobb %1, convex %2, apical rotation %3</source>
        <translation>Cobb %1, konvex %2, apikale Rotation %3</translation>
    </message>
    <message>
        <source>Most rotated: %1 (%2)</source>
        <translation>Am stärksten rotiert: %1 (%2)</translation>
    </message>
    <message>
        <source>Classification</source>
        <translation>Klassifikation</translation>
    </message>
    <message>
        <source>Lenke type</source>
        <translation>Lenke-Typ</translation>
    </message>
    <message>
        <source>undefined: %1</source>
        <translation>nicht definiert: %1</translation>
    </message>
    <message>
        <source>Cervical lordosis C2–C7</source>
        <translation>Zervikale Lordose C2–C7</translation>
    </message>
</context>
<context>
    <name>spine::widgets::CoronalCurveDialog</name>
    <message>
        <source>Coronal Curve</source>
        <translation>Koronale Krümmung</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>Right (dextro)</source>
        <translation>Rechts (dextrokonvex)</translation>
    </message>
    <message>
        <source>Left (levo)</source>
        <translation>Links (levokonvex)</translation>
    </message>
    <message>
        <source>Upper end vertebra:</source>
        <translation>Oberer Endwirbel:</translation>
    </message>
    <message>
        <source>Apical vertebra:</source>
        <translation>Scheitelwirbel:</translation>
    </message>
    <message>
        <source>Lower end vertebra:</source>
        <translation>Unterer Endwirbel:</translation>
    </message>
    <message>
        <source>Cobb angle:</source>
        <translation>Cobb-Winkel:</translation>
    </message>
    <message>
        <source>Convex to the patient&apos;s:</source>
        <translation>Konvex zur Seite des Patienten:</translation>
    </message>
    <message>
        <source>Apical axial rotation:</source>
        <translation>Apikale axiale Rotation:</translation>
    </message>
    <message>
        <source>Share taken by body wedging:</source>
        <translation>Anteil der Wirbelkörper-Keilform:</translation>
    </message>
    <message>
        <source>Part of the Cobb angle taken by wedge-shaped vertebral bodies; the rest is taken by the discs.</source>
        <translation>Anteil des Cobb-Winkels, den keilförmige Wirbelkörper übernehmen; den Rest übernehmen die Bandscheiben.</translation>
    </message>
    <message>
        <source>Axial rotation of the apical vertebra towards the convexity.</source>
        <translation>Axiale Rotation des Scheitelwirbels zur Konvexität hin.</translation>
    </message>
    <message>
        <source>The apex must lie between the upper and the lower end vertebrae (upper end above the apex, apex above the lower end).</source>
        <translation>Der Scheitel muss zwischen dem oberen und dem unteren Endwirbel liegen (oberer Endwirbel über dem Scheitel, Scheitel über dem unteren Endwirbel).</translation>
    </message>
</context>
<context>
    <name>spine::widgets::DimensionTable</name>
    <message>
        <source>Value Refused</source>
        <translation>Wert abgelehnt</translation>
    </message>
    <message>
        <source>Double-click a cell to edit it (mm or degrees). Tinted cells differ from the template; hover over a cell for its template (published normal) value and normal range (template ±30 %).</source>
        <translation>Zum Bearbeiten eine Zelle doppelklicken (mm oder Grad). Getönte Zellen weichen von der Vorlage ab; über einer Zelle erscheinen ihr Vorlagenwert (publizierter Normalwert) und der Normalbereich (Vorlage ±30 %).</translation>
    </message>
</context>
<context>
    <name>spine::widgets::DimensionTableModel</name>
    <message>
        <source>Sacrum (S1)</source>
        <translation>Kreuzbein (S1)</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>%1 · %2: not used at this level</source>
        <translation>%1 · %2: auf dieser Höhe nicht verwendet</translation>
    </message>
    <message>
        <source>%1 · %2: %3 %4 · template (published normal, scaled to the subject): %5 %4 · %6: %7–%8 %4</source>
        <translation>%1 · %2: %3 %4 · Vorlage (publizierter Normalwert, auf den Probanden skaliert): %5 %4 · %6: %7–%8 %4</translation>
    </message>
    <message>
        <source>%1
(%2)</source>
        <translation>%1
(%2)</translation>
    </message>
    <message>
        <source>%1 in %2. Hover over a cell for the template value and the normal range.</source>
        <translation>%1 in %2. Über einer Zelle erscheinen Vorlagenwert und Normalbereich.</translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a number. Enter the value in %3.</source>
        <translation>%1: „%2“ ist keine Zahl. Den Wert in %3 eingeben.</translation>
    </message>
    <message>
        <source>%1: %2 %3 is impossible: a length must be positive.</source>
        <translation>%1: %2 %3 ist unmöglich: eine Länge muss positiv sein.</translation>
    </message>
    <message>
        <source>%1: the spinal canal (%2 mm) must be narrower than the transverse process span (%3 mm). The value was not changed.</source>
        <translation>%1: Der Spinalkanal (%2 mm) muss schmaler sein als die Spannweite der Querfortsätze (%3 mm). Der Wert wurde nicht geändert.</translation>
    </message>
    <message>
        <source>Set %1 to %2 %3</source>
        <translation>%1 auf %2 %3 setzen</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>normal range (template ±30 %, at least ±5°)</source>
        <translation>Normalbereich (Vorlage ±30 %, mindestens ±5°)</translation>
    </message>
    <message>
        <source>normal range (template ±30 %)</source>
        <translation>Normalbereich (Vorlage ±30 %)</translation>
    </message>
    <message>
        <source>%1: %2 %3 is outside the normal range %4–%5 %3 (template ±30 %). The value was not changed.</source>
        <translation>%1: %2 %3 liegt außerhalb des Normalbereichs %4–%5 %3 (Vorlage ±30 %). Der Wert wurde nicht geändert.</translation>
    </message>
</context>
<context>
    <name>spine::widgets::FeParametersDialog</name>
    <message>
        <source>Material Parameters</source>
        <translation>Materialparameter</translation>
    </message>
    <message>
        <source>Every solve of this project uses these parameters of the beam model. They are saved with the project, so its results can be reproduced from the project alone.</source>
        <translation>Jede Lösung dieses Projekts verwendet diese Parameter des Balkenmodells. Sie werden mit dem Projekt gespeichert, sodass seine Ergebnisse allein aus dem Projekt reproduziert werden können.</translation>
    </message>
    <message>
        <source>the data file has changed since</source>
        <translation>die Datendatei hat sich seitdem geändert</translation>
    </message>
    <message>
        <source>the same as the data file</source>
        <translation>wie in der Datendatei</translation>
    </message>
    <message>
        <source>%1 (%2 bytes): %3</source>
        <translation>%1 (%2 Bytes): %3</translation>
    </message>
    <message>
        <source>Read from: not from data files.</source>
        <translation>Gelesen aus: keinen Datendateien.</translation>
    </message>
    <message>
        <source>Read from resources/data/fe: %1.</source>
        <translation>Gelesen aus resources/data/fe: %1.</translation>
    </message>
    <message>
        <source>Flexion–extension
(N·m/°)</source>
        <translation>Flexion–Extension
(N·m/°)</translation>
    </message>
    <message>
        <source>Lateral bending
(N·m/°)</source>
        <translation>Seitneigung
(N·m/°)</translation>
    </message>
    <message>
        <source>Axial rotation
(N·m/°)</source>
        <translation>Axiale Rotation
(N·m/°)</translation>
    </message>
    <message>
        <source>Ligament C–C
(N/mm)</source>
        <translation>Band C–C
(N/mm)</translation>
    </message>
    <message>
        <source>Ligament D–D
(N/mm)</source>
        <translation>Band D–D
(N/mm)</translation>
    </message>
    <message>
        <source>Ligament E–E
(N/mm)</source>
        <translation>Band E–E
(N/mm)</translation>
    </message>
    <message>
        <source>Disc density (kg/m³)</source>
        <translation>Dichte der Bandscheiben (kg/m³)</translation>
    </message>
    <message>
        <source>Disc Poisson&apos;s ratio</source>
        <translation>Querkontraktionszahl der Bandscheiben</translation>
    </message>
    <message>
        <source>Disc shear coefficient (Timoshenko κ)</source>
        <translation>Schubkorrekturfaktor der Bandscheiben (Timoshenko κ)</translation>
    </message>
    <message>
        <source>Sacrum–pelvis Young&apos;s modulus (MPa)</source>
        <translation>Elastizitätsmodul Kreuzbein–Becken (MPa)</translation>
    </message>
    <message>
        <source>Sacrum–pelvis beam radius (mm)</source>
        <translation>Balkenradius Kreuzbein–Becken (mm)</translation>
    </message>
    <message>
        <source>Ligament toe-region strain</source>
        <translation>Dehnung am Ende des Anlaufbereichs der Bänder</translation>
    </message>
    <message>
        <source>Beam elements per disc</source>
        <translation>Balkenelemente je Bandscheibe</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Use the Data Files&apos; Values</source>
        <translation>Werte der Datendateien übernehmen</translation>
    </message>
    <message>
        <source>Replace the project&apos;s parameters by those of the data files in resources/data/fe (one undoable change).</source>
        <translation>Die Parameter des Projekts durch die der Datendateien in resources/data/fe ersetzen (eine rückgängig machbare Änderung).</translation>
    </message>
</context>
<context>
    <name>spine::widgets::LoadTableModel</name>
    <message>
        <source>Force</source>
        <translation>Kraft</translation>
    </message>
    <message>
        <source>Moment</source>
        <translation>Moment</translation>
    </message>
    <message>
        <source>Follower load</source>
        <translation>Folgelast</translation>
    </message>
    <message>
        <source>centre</source>
        <translation>Mitte</translation>
    </message>
    <message>
        <source>A compressive follower load (N) along the line of the vertebral body centres from %1 to %2 (Patwardhan).</source>
        <translation>Eine komprimierende Folgelast (N) entlang der Linie der Wirbelkörpermitten von %1 bis %2 (Patwardhan).</translation>
    </message>
    <message>
        <source>Ticked: the load turns with the vertebra (fixed in its frame). Unticked: it keeps its direction in the world.</source>
        <translation>Angekreuzt: Die Last dreht sich mit dem Wirbel (fest in seinem Koordinatensystem). Nicht angekreuzt: Sie behält ihre Richtung im Weltsystem.</translation>
    </message>
    <message>
        <source>Force in newtons (world axes: X anterior, Y superior, Z right) at a point of the vertebra: its body centre or landmark A-E.</source>
        <translation>Kraft in Newton (Weltachsen: X anterior, Y kranial, Z rechts) an einem Punkt des Wirbels: seiner Wirbelkörpermitte oder einer Landmarke A-E.</translation>
    </message>
    <message>
        <source>Moment in newton metres about the world axes (X anterior, Y superior, Z right).</source>
        <translation>Moment in Newtonmetern um die Weltachsen (X anterior, Y kranial, Z rechts).</translation>
    </message>
    <message>
        <source>load %1</source>
        <translation>Last %1</translation>
    </message>
    <message>
        <source>Edit %1</source>
        <translation>%1 bearbeiten</translation>
    </message>
    <message>
        <source>Change %1 to a %2</source>
        <translation>%1 ändern in: %2</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a level of the model.</source>
        <translation>%1: „%2“ ist kein Segment des Modells.</translation>
    </message>
    <message>
        <source>%1: the point must be the centre or a landmark A-E, not &quot;%2&quot;.</source>
        <translation>%1: Der Punkt muss die Mitte oder eine Landmarke A-E sein, nicht „%2“.</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a number.</source>
        <translation>%1: „%2“ ist keine Zahl.</translation>
    </message>
    <message>
        <source>%1: %2 is far beyond any physiological load (at most 100 000 N or N m).</source>
        <translation>%1: %2 liegt weit über jeder physiologischen Last (höchstens 100 000 N bzw. N m).</translation>
    </message>
    <message>
        <source>%1: a follower load is a compression: give a positive force (N).</source>
        <translation>%1: Eine Folgelast ist eine Kompression: eine positive Kraft (N) angeben.</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Typ</translation>
    </message>
    <message>
        <source>Level / from</source>
        <translation>Segment / von</translation>
    </message>
    <message>
        <source>Point / to</source>
        <translation>Punkt / bis</translation>
    </message>
    <message>
        <source>X (N, N m)</source>
        <translation>X (N, N m)</translation>
    </message>
    <message>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <source>Z</source>
        <translation>Z</translation>
    </message>
    <message>
        <source>Follows vertebra</source>
        <translation>Folgt dem Wirbel</translation>
    </message>
    <message>
        <source>%1 + (%2, %3, %4) mm</source>
        <translation>%1 + (%2, %3, %4) mm</translation>
    </message>
</context>
<context>
    <name>spine::widgets::ModelTree</name>
    <message>
        <source>Structure</source>
        <translation>Struktur</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>Details</translation>
    </message>
    <message>
        <source>Select a level or disc to highlight it in the 3D view and show its properties.</source>
        <translation>Wählen Sie ein Segment oder eine Bandscheibe, um es in der 3D-Ansicht hervorzuheben und seine Eigenschaften zu zeigen.</translation>
    </message>
    <message>
        <source>Cervical spine</source>
        <translation>Halswirbelsäule</translation>
    </message>
    <message>
        <source>Thoracic spine</source>
        <translation>Brustwirbelsäule</translation>
    </message>
    <message>
        <source>Lumbar spine</source>
        <translation>Lendenwirbelsäule</translation>
    </message>
    <message>
        <source>Sacrum and pelvis</source>
        <translation>Kreuzbein und Becken</translation>
    </message>
    <message>
        <source>Sacrum</source>
        <translation>Kreuzbein</translation>
    </message>
    <message>
        <source>Pelvis</source>
        <translation>Becken</translation>
    </message>
    <message>
        <source>%1 kg</source>
        <translation>%1 kg</translation>
    </message>
    <message>
        <source>Segment mass carried by this level</source>
        <translation>Von diesem Segment getragene Masse</translation>
    </message>
    <message>
        <source>Intervertebral discs</source>
        <translation>Bandscheiben</translation>
    </message>
    <message>
        <source>joint</source>
        <translation>Gelenk</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>Atlanto-axial joint (no disc)</source>
        <translation>Atlantoaxialgelenk (keine Bandscheibe)</translation>
    </message>
    <message>
        <source>Disc mid-height</source>
        <translation>Mittlere Bandscheibenhöhe</translation>
    </message>
</context>
<context>
    <name>spine::widgets::PatientPanel</name>
    <message>
        <source>male</source>
        <translation>männlich</translation>
    </message>
    <message>
        <source>female</source>
        <translation>weiblich</translation>
    </message>
    <message>
        <source>Thoracic kyphosis (T1–T12)</source>
        <translation>Thorakale Kyphose (T1–T12)</translation>
    </message>
    <message>
        <source>Lumbar lordosis (T12–S1)</source>
        <translation>Lumbale Lordose (T12–S1)</translation>
    </message>
    <message>
        <source>Pelvic incidence</source>
        <translation>Beckeninzidenz (Pelvic Incidence)</translation>
    </message>
    <message>
        <source>Pelvic tilt</source>
        <translation>Beckenkippung (Pelvic Tilt)</translation>
    </message>
    <message>
        <source>Subject</source>
        <translation>Proband</translation>
    </message>
    <message>
        <source> cm</source>
        <translation> cm</translation>
    </message>
    <message>
        <source> kg</source>
        <translation> kg</translation>
    </message>
    <message>
        <source>Male</source>
        <translation>Männlich</translation>
    </message>
    <message>
        <source>Female</source>
        <translation>Weiblich</translation>
    </message>
    <message>
        <source>Scale to Subject</source>
        <translation>Auf Probanden skalieren</translation>
    </message>
    <message>
        <source>Scale every length of the spine with the stature and the segment masses with the body mass (de Leva 1996, by sex). Angles are kept.</source>
        <translation>Alle Längen der Wirbelsäule mit der Körpergröße und die Segmentmassen mit der Körpermasse skalieren (de Leva 1996, nach Geschlecht). Winkel bleiben erhalten.</translation>
    </message>
    <message>
        <source>Height:</source>
        <translation>Größe:</translation>
    </message>
    <message>
        <source>Mass:</source>
        <translation>Masse:</translation>
    </message>
    <message>
        <source>Sex:</source>
        <translation>Geschlecht:</translation>
    </message>
    <message>
        <source>Sagittal profile</source>
        <translation>Sagittales Profil</translation>
    </message>
    <message>
        <source>&lt;b&gt;Cobb angle&lt;/b&gt;</source>
        <translation>&lt;b&gt;Cobb-Winkel&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Requested&lt;/b&gt;</source>
        <translation>&lt;b&gt;Vorgegeben&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Measured&lt;/b&gt;</source>
        <translation>&lt;b&gt;Gemessen&lt;/b&gt;</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>Sacral slope = pelvic incidence − pelvic tilt.</source>
        <translation>Sakrale Neigung = Beckeninzidenz − Beckenkippung.</translation>
    </message>
    <message>
        <source>Coronal curves (scoliosis)</source>
        <translation>Koronale Krümmungen (Skoliose)</translation>
    </message>
    <message>
        <source>Upper
end</source>
        <translation>Oberer
Endwirbel</translation>
    </message>
    <message>
        <source>Apex</source>
        <translation>Scheitel</translation>
    </message>
    <message>
        <source>Lower
end</source>
        <translation>Unterer
Endwirbel</translation>
    </message>
    <message>
        <source>Cobb
(°)</source>
        <translation>Cobb
(°)</translation>
    </message>
    <message>
        <source>Convex</source>
        <translation>Konvex</translation>
    </message>
    <message>
        <source>Apical
rotation (°)</source>
        <translation>Apikale
Rotation (°)</translation>
    </message>
    <message>
        <source>Add…</source>
        <translation>Hinzufügen…</translation>
    </message>
    <message>
        <source>Edit…</source>
        <translation>Bearbeiten…</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Clinical measures (of the current spine)</source>
        <translation>Klinische Messwerte (der aktuellen Wirbelsäule)</translation>
    </message>
    <message>
        <source>The spine is sized for %1 cm, %2 kg, %3.</source>
        <translation>Die Wirbelsäule ist bemessen für %1 cm, %2 kg, %3.</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>right</source>
        <translation>rechts</translation>
    </message>
    <message>
        <source>left</source>
        <translation>links</translation>
    </message>
    <message>
        <source>Body wedging takes %1 % of the Cobb angle</source>
        <translation>Die Wirbelkörper-Keilform übernimmt %1 % des Cobb-Winkels</translation>
    </message>
    <message>
        <source>Change Refused</source>
        <translation>Änderung abgelehnt</translation>
    </message>
    <message>
        <source>The spine could not be scaled to the subject: %1</source>
        <translation>Die Wirbelsäule konnte nicht auf den Probanden skaliert werden: %1</translation>
    </message>
    <message>
        <source>Scale to subject %1 cm, %2 kg, %3</source>
        <translation>Auf Probanden skalieren: %1 cm, %2 kg, %3</translation>
    </message>
    <message>
        <source>Set %1 to %2°</source>
        <translation>%1 auf %2° setzen</translation>
    </message>
    <message>
        <source>Add coronal curve %1–%2</source>
        <translation>Koronale Krümmung %1–%2 hinzufügen</translation>
    </message>
    <message>
        <source>Edit coronal curve %1–%2</source>
        <translation>Koronale Krümmung %1–%2 bearbeiten</translation>
    </message>
    <message>
        <source>Remove coronal curve %1–%2</source>
        <translation>Koronale Krümmung %1–%2 entfernen</translation>
    </message>
    <message>
        <source>Add Coronal Curve</source>
        <translation>Koronale Krümmung hinzufügen</translation>
    </message>
    <message>
        <source>Edit Coronal Curve</source>
        <translation>Koronale Krümmung bearbeiten</translation>
    </message>
    <message>
        <source>Cervical lordosis (C2–C7)</source>
        <translation>Zervikale Lordose (C2–C7)</translation>
    </message>
    <message>
        <source>Proximal thoracic</source>
        <translation>Proximal thorakal</translation>
    </message>
    <message>
        <source>Main thoracic</source>
        <translation>Hauptthorakal</translation>
    </message>
    <message>
        <source>Thoracolumbar / lumbar</source>
        <translation>Thorakolumbal / lumbal</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1: %2° to %3°&lt;/b&gt; (%4)&lt;br&gt;%5&lt;br&gt;&lt;i&gt;%6&lt;/i&gt;</source>
        <translation>&lt;b&gt;%1: %2° bis %3°&lt;/b&gt; (%4)&lt;br&gt;%5&lt;br&gt;&lt;i&gt;%6&lt;/i&gt;</translation>
    </message>
    <message>
        <source>Normal ranges unavailable: %1</source>
        <translation>Normalbereiche nicht verfügbar: %1</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>%1–%2°</source>
        <translation>%1–%2°</translation>
    </message>
    <message>
        <source>Outside the normal range %1–%2° (%3)</source>
        <translation>Außerhalb des Normalbereichs %1–%2° (%3)</translation>
    </message>
    <message>
        <source>Within the normal range</source>
        <translation>Im Normalbereich</translation>
    </message>
    <message>
        <source>&lt;b&gt;Normal&lt;/b&gt;</source>
        <translation>&lt;b&gt;Normal&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Published normal ranges (hover a range for its source)</source>
        <translation>Publizierte Normalbereiche (über einem Bereich erscheint seine Quelle)</translation>
    </message>
    <message>
        <source>Side-bending Cobb angles (for the Lenke type)</source>
        <translation>Cobb-Winkel in Seitneigung (Bending-Aufnahme, für den Lenke-Typ)</translation>
    </message>
    <message>
        <source>not measured</source>
        <translation>nicht gemessen</translation>
    </message>
    <message>
        <source>Cobb angle of this curve on the side-bending radiograph towards its convexity; a curve of 25° or more on bending is structural (Lenke et al. 2001)</source>
        <translation>Cobb-Winkel dieser Krümmung auf der Bending-Aufnahme (Seitneigung zur Konvexität hin); eine Krümmung von 25° oder mehr in Seitneigung ist strukturell (Lenke et al. 2001)</translation>
    </message>
    <message>
        <source>Used only for the classification; not part of the spine.</source>
        <translation>Nur für die Klassifikation verwendet; nicht Teil der Wirbelsäule.</translation>
    </message>
</context>
<context>
    <name>spine::widgets::PropertiesPanel</name>
    <message>
        <source>Upper endplate width</source>
        <translation>Breite der oberen Deckplatte</translation>
    </message>
    <message>
        <source>Upper endplate depth</source>
        <translation>Tiefe der oberen Deckplatte</translation>
    </message>
    <message>
        <source>Lower endplate width</source>
        <translation>Breite der unteren Deckplatte</translation>
    </message>
    <message>
        <source>Lower endplate depth</source>
        <translation>Tiefe der unteren Deckplatte</translation>
    </message>
    <message>
        <source>Anterior body height</source>
        <translation>Vordere Wirbelkörperhöhe</translation>
    </message>
    <message>
        <source>Posterior body height</source>
        <translation>Hintere Wirbelkörperhöhe</translation>
    </message>
    <message>
        <source>Pedicle width</source>
        <translation>Pedikelbreite</translation>
    </message>
    <message>
        <source>Pedicle height</source>
        <translation>Pedikelhöhe</translation>
    </message>
    <message>
        <source>Pedicle length</source>
        <translation>Pedikellänge</translation>
    </message>
    <message>
        <source>Spinal canal width</source>
        <translation>Spinalkanalbreite</translation>
    </message>
    <message>
        <source>Spinal canal depth</source>
        <translation>Spinalkanaltiefe</translation>
    </message>
    <message>
        <source>Lamina thickness</source>
        <translation>Laminadicke</translation>
    </message>
    <message>
        <source>Transverse process span</source>
        <translation>Spannweite der Querfortsätze</translation>
    </message>
    <message>
        <source>Transverse process sweep</source>
        <translation>Rückneigung der Querfortsätze</translation>
    </message>
    <message>
        <source>Spinous process length</source>
        <translation>Dornfortsatzlänge</translation>
    </message>
    <message>
        <source>Spinous process inclination</source>
        <translation>Neigung des Dornfortsatzes</translation>
    </message>
    <message>
        <source>Facet width</source>
        <translation>Facettenbreite</translation>
    </message>
    <message>
        <source>Facet height</source>
        <translation>Facettenhöhe</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>%1 / %2 / %3</source>
        <translation>%1 / %2 / %3</translation>
    </message>
    <message>
        <source>Property</source>
        <translation>Eigenschaft</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Level</source>
        <translation>Segment</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Mass</source>
        <translation>Masse</translation>
    </message>
    <message>
        <source>%1 kg</source>
        <translation>%1 kg</translation>
    </message>
    <message>
        <source>Segment mass carried by this level</source>
        <translation>Von diesem Segment getragene Masse</translation>
    </message>
    <message>
        <source>Body centre X / Y / Z (mm)</source>
        <translation>Wirbelkörpermitte X / Y / Z (mm)</translation>
    </message>
    <message>
        <source>Origin of the level frame in the world frame (X anterior, Y superior, Z right)</source>
        <translation>Ursprung des Segment-Koordinatensystems im Weltsystem (X anterior, Y kranial, Z rechts)</translation>
    </message>
    <message>
        <source>Dimensions</source>
        <translation>Abmessungen</translation>
    </message>
    <message>
        <source>Landmarks, world X / Y / Z (mm)</source>
        <translation>Landmarken, Welt X / Y / Z (mm)</translation>
    </message>
    <message>
        <source>World frame: X anterior, Y superior, Z to the patient&apos;s right; origin at the centre of the hip axis</source>
        <translation>Weltsystem: X anterior, Y kranial, Z zur rechten Seite des Patienten; Ursprung in der Mitte der Hüftachse</translation>
    </message>
    <message>
        <source>A  upper endplate centre</source>
        <translation>A  Mitte der oberen Deckplatte</translation>
    </message>
    <message>
        <source>B  lower endplate centre</source>
        <translation>B  Mitte der unteren Deckplatte</translation>
    </message>
    <message>
        <source>C  left transverse process tip</source>
        <translation>C  Spitze des linken Querfortsatzes</translation>
    </message>
    <message>
        <source>D  right transverse process tip</source>
        <translation>D  Spitze des rechten Querfortsatzes</translation>
    </message>
    <message>
        <source>E  spinous process tip</source>
        <translation>E  Spitze des Dornfortsatzes</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Gelenk</translation>
    </message>
    <message>
        <source>Disc</source>
        <translation>Bandscheibe</translation>
    </message>
    <message>
        <source>Upper level</source>
        <translation>Oberes Segment</translation>
    </message>
    <message>
        <source>Lower level</source>
        <translation>Unteres Segment</translation>
    </message>
    <message>
        <source>Mid-height</source>
        <translation>Mittlere Höhe</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>Breite</translation>
    </message>
    <message>
        <source>Depth</source>
        <translation>Tiefe</translation>
    </message>
    <message>
        <source>No level selected</source>
        <translation>Kein Segment ausgewählt</translation>
    </message>
    <message>
        <source>Click a vertebra in the 3D view, or choose a level in the Model panel, to see its dimensions and landmarks.</source>
        <translation>Klicken Sie einen Wirbel in der 3D-Ansicht an oder wählen Sie ein Segment im Bereich „Modell“, um seine Abmessungen und Landmarken zu sehen.</translation>
    </message>
    <message>
        <source>Surface</source>
        <translation>Oberfläche</translation>
    </message>
    <message>
        <source>Scanned: %1</source>
        <translation>Gescannt: %1</translation>
    </message>
    <message>
        <source>Drawn with the registered scan instead of the template mesh (File ▸ Use Template Surface goes back)</source>
        <translation>Mit dem registrierten Scan statt mit dem Oberflächennetz der Vorlage dargestellt (Datei ▸ Vorlagenoberfläche verwenden kehrt zur Vorlage zurück)</translation>
    </message>
    <message>
        <source>Template (from the dimensions)</source>
        <translation>Vorlage (aus den Abmessungen)</translation>
    </message>
</context>
<context>
    <name>spine::widgets::RadiographPanel</name>
    <message>
        <source>S1 (sacrum)</source>
        <translation>S1 (Kreuzbein)</translation>
    </message>
    <message>
        <source>Left click:</source>
        <translation>Linksklick:</translation>
    </message>
    <message>
        <source>&amp;Navigate (drag to pan)</source>
        <translation>&amp;Navigieren (ziehen zum Verschieben)</translation>
    </message>
    <message>
        <source>&amp;Calibrate (click both ends of the marker)</source>
        <translation>&amp;Kalibrieren (beide Enden des Markers anklicken)</translation>
    </message>
    <message>
        <source>&amp;Mark endplates (two corners each)</source>
        <translation>Deckplatten &amp;markieren (je zwei Ecken)</translation>
    </message>
    <message>
        <source>Marker length:</source>
        <translation>Markerlänge:</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Known length of the calibration marker (ruler, ball diameter) you click</source>
        <translation>Bekannte Länge des Kalibriermarkers (Lineal, Kugeldurchmesser), den Sie anklicken</translation>
    </message>
    <message>
        <source>Snap within:</source>
        <translation>Einrasten innerhalb:</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Clicks snap to the strongest bone edge within this distance (0: no snapping)</source>
        <translation>Klicks rasten an der stärksten Knochenkante innerhalb dieses Abstands ein (0: kein Einrasten)</translation>
    </message>
    <message>
        <source>&amp;Fit Spine</source>
        <translation>Wirbelsäule an&amp;passen</translation>
    </message>
    <message>
        <source>Fit the template&apos;s vertebrae to the marks of both radiographs (biplanar reconstruction)</source>
        <translation>Die Wirbel der Vorlage an die Markierungen beider Röntgenbilder anpassen (biplanare Rekonstruktion)</translation>
    </message>
    <message>
        <source>&amp;Apply to Patient</source>
        <translation>Auf Patienten &amp;übernehmen</translation>
    </message>
    <message>
        <source>Set the patient&apos;s curves (coronal Cobb angles, kyphosis, lordosis) to those of the fitted spine, as one undoable edit</source>
        <translation>Die Krümmungen des Patienten (koronale Cobb-Winkel, Kyphose, Lordose) auf die der angepassten Wirbelsäule setzen, als eine rückgängig machbare Änderung</translation>
    </message>
    <message>
        <source>Cobb angles from the marks</source>
        <translation>Cobb-Winkel aus den Markierungen</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Aufnahme</translation>
    </message>
    <message>
        <source>End vertebrae</source>
        <translation>Endwirbel</translation>
    </message>
    <message>
        <source>Apex</source>
        <translation>Scheitel</translation>
    </message>
    <message>
        <source>Cobb</source>
        <translation>Cobb</translation>
    </message>
    <message>
        <source>Convexity</source>
        <translation>Konvexität</translation>
    </message>
    <message>
        <source>Curves of 10° or more; end vertebrae are the most tilted endplates, as measured on the film.</source>
        <translation>Krümmungen ab 10°; Endwirbel sind die Wirbel mit den am stärksten geneigten Deckplatten, wie auf dem Bild gemessen.</translation>
    </message>
    <message>
        <source>Biplanar fit</source>
        <translation>Biplanare Anpassung</translation>
    </message>
    <message>
        <source>Mark the endplates of the same vertebrae on both radiographs, then Fit Spine. The fitted vertebrae are drawn in green over the images.</source>
        <translation>Die Deckplatten derselben Wirbel auf beiden Röntgenbildern markieren, dann „Wirbelsäule anpassen“. Die angepassten Wirbel werden grün über die Bilder gezeichnet.</translation>
    </message>
    <message>
        <source>AP (coronal) radiograph</source>
        <translation>Röntgenbild a.-p. (koronal)</translation>
    </message>
    <message>
        <source>lateral (sagittal) radiograph</source>
        <translation>Röntgenbild seitlich (sagittal)</translation>
    </message>
    <message>
        <source>&lt;b&gt;AP (coronal)&lt;/b&gt;</source>
        <translation>&lt;b&gt;a.-p. (koronal)&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Lateral (sagittal)&lt;/b&gt;</source>
        <translation>&lt;b&gt;Seitlich (sagittal)&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Load AP…</source>
        <translation>Bild a.-p. laden…</translation>
    </message>
    <message>
        <source>Load Lateral…</source>
        <translation>Bild seitlich laden…</translation>
    </message>
    <message>
        <source>PNG, JPEG, TIFF or DICOM</source>
        <translation>PNG, JPEG, TIFF oder DICOM</translation>
    </message>
    <message>
        <source>AP: patient&apos;s right on the left</source>
        <translation>a.-p.: rechte Seite des Patienten links</translation>
    </message>
    <message>
        <source>PA: patient&apos;s right on the right</source>
        <translation>p.-a.: rechte Seite des Patienten rechts</translation>
    </message>
    <message>
        <source>Facing right (anterior on the right)</source>
        <translation>Blick nach rechts (anterior rechts)</translation>
    </message>
    <message>
        <source>Facing left (anterior on the left)</source>
        <translation>Blick nach links (anterior links)</translation>
    </message>
    <message>
        <source>That click is outside the %1: click on the image.</source>
        <translation>Der Klick liegt außerhalb des Bildes (%1): auf das Bild klicken.</translation>
    </message>
    <message>
        <source>Next:</source>
        <translation>Als Nächstes:</translation>
    </message>
    <message>
        <source>upper endplate</source>
        <translation>obere Deckplatte</translation>
    </message>
    <message>
        <source>lower endplate</source>
        <translation>untere Deckplatte</translation>
    </message>
    <message>
        <source>Undo Mark</source>
        <translation>Markierung zurücknehmen</translation>
    </message>
    <message>
        <source>Remove the last endplate marked on this radiograph</source>
        <translation>Die zuletzt auf diesem Röntgenbild markierte Deckplatte entfernen</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Remove every mark on this radiograph</source>
        <translation>Alle Markierungen auf diesem Röntgenbild entfernen</translation>
    </message>
    <message>
        <source>Clear Marks</source>
        <translation>Markierungen löschen</translation>
    </message>
    <message>
        <source>Remove every mark on the %1?</source>
        <translation>Alle Markierungen auf dem %1 entfernen?</translation>
    </message>
    <message>
        <source>Radiographs</source>
        <translation>Röntgenbilder</translation>
    </message>
    <message>
        <source>Load AP Radiograph</source>
        <translation>Röntgenbild a.-p. laden</translation>
    </message>
    <message>
        <source>Load Lateral Radiograph</source>
        <translation>Seitliches Röntgenbild laden</translation>
    </message>
    <message>
        <source>Radiographs (*.png *.jpg *.jpeg *.tif *.tiff *.dcm *.dicom);;DICOM (*.dcm *.dicom *);;All files (*)</source>
        <translation>Röntgenbilder (*.png *.jpg *.jpeg *.tif *.tiff *.dcm *.dicom);;DICOM (*.dcm *.dicom *);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Replace Radiograph</source>
        <translation>Röntgenbild ersetzen</translation>
    </message>
    <message>
        <source>The %1 has %2 marked endplates. Loading another image removes them. Load it anyway?</source>
        <translation>Das %1 hat %2 markierte Deckplatten. Das Laden eines anderen Bildes entfernt sie. Trotzdem laden?</translation>
    </message>
    <message>
        <source>The %1 could not be loaded: %2</source>
        <translation>Das %1 konnte nicht geladen werden: %2</translation>
    </message>
    <message>
        <source>Loaded %1 (%2 × %3 pixels).</source>
        <translation>%1 geladen (%2 × %3 Pixel).</translation>
    </message>
    <message>
        <source>This DICOM file carries no usable pixel spacing: calibrate it with a marker of known length before fitting.</source>
        <translation>Diese DICOM-Datei enthält keinen verwendbaren Pixelabstand: Vor dem Anpassen mit einem Marker bekannter Länge kalibrieren.</translation>
    </message>
    <message>
        <source>The image has no pixel spacing: calibrate it with a marker of known length before fitting.</source>
        <translation>Das Bild hat keinen Pixelabstand: Vor dem Anpassen mit einem Marker bekannter Länge kalibrieren.</translation>
    </message>
    <message>
        <source>(%1)</source>
        <translation>(%1)</translation>
    </message>
    <message>
        <source>Load the %1 first.</source>
        <translation>Zuerst das %1 laden.</translation>
    </message>
    <message>
        <source>Calibration refused: %1</source>
        <translation>Kalibrierung abgelehnt: %1</translation>
    </message>
    <message>
        <source>%1 calibrated: %2 mm per pixel from a %3 mm marker (%4 pixels).</source>
        <translation>%1 kalibriert: %2 mm pro Pixel aus einem Marker von %3 mm (%4 Pixel).</translation>
    </message>
    <message>
        <source>AP radiograph</source>
        <translation>Röntgenbild a.-p.</translation>
    </message>
    <message>
        <source>Lateral radiograph</source>
        <translation>Seitliches Röntgenbild</translation>
    </message>
    <message>
        <source>%1 %2 endplate</source>
        <translation>%2 Deckplatte %1</translation>
    </message>
    <message>
        <source>upper</source>
        <translation>obere</translation>
    </message>
    <message>
        <source>lower</source>
        <translation>untere</translation>
    </message>
    <message>
        <source>%1 marked, snapped to the bone edge.</source>
        <translation>Markiert: %1, an der Knochenkante eingerastet.</translation>
    </message>
    <message>
        <source>%1 marked where you clicked (no strong edge nearby).</source>
        <translation>Markiert: %1, an der angeklickten Stelle (keine deutliche Kante in der Nähe).</translation>
    </message>
    <message>
        <source>No mark to undo on the %1.</source>
        <translation>Auf dem %1 gibt es keine Markierung zum Zurücknehmen.</translation>
    </message>
    <message>
        <source>Removed the %1 %2 endplate.</source>
        <translation>Entfernt: %2 Deckplatte %1.</translation>
    </message>
    <message>
        <source>Cobb angles could not be measured: %1</source>
        <translation>Cobb-Winkel konnten nicht gemessen werden: %1</translation>
    </message>
    <message>
        <source>The marks changed: Fit Spine again.</source>
        <translation>Die Markierungen haben sich geändert: erneut „Wirbelsäule anpassen“.</translation>
    </message>
    <message>
        <source>No image. Load a PNG, JPEG, TIFF or DICOM radiograph.</source>
        <translation>Kein Bild. Ein Röntgenbild als PNG, JPEG, TIFF oder DICOM laden.</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c0392b&apos;&gt;Image not found: %1&lt;/span&gt; (its %2 marks are kept)</source>
        <translation>&lt;span style=&apos;color:#c0392b&apos;&gt;Bild nicht gefunden: %1&lt;/span&gt; (seine %2 Markierungen bleiben erhalten)</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c0392b&apos;&gt;not calibrated&lt;/span&gt; — use Calibrate</source>
        <translation>&lt;span style=&apos;color:#c0392b&apos;&gt;nicht kalibriert&lt;/span&gt; — „Kalibrieren“ verwenden</translation>
    </message>
    <message>
        <source>DICOM Pixel Spacing</source>
        <translation>DICOM Pixel Spacing</translation>
    </message>
    <message>
        <source>DICOM Imager Pixel Spacing (at the detector)</source>
        <translation>DICOM Imager Pixel Spacing (am Detektor)</translation>
    </message>
    <message>
        <source>DICOM Imager Pixel Spacing ÷ magnification</source>
        <translation>DICOM Imager Pixel Spacing ÷ Vergrößerung</translation>
    </message>
    <message>
        <source>DICOM Nominal Scanned Pixel Spacing</source>
        <translation>DICOM Nominal Scanned Pixel Spacing</translation>
    </message>
    <message>
        <source>marker of %1 mm</source>
        <translation>Marker von %1 mm</translation>
    </message>
    <message>
        <source>file</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>%1 mm/pixel (%2)</source>
        <translation>%1 mm/Pixel (%2)</translation>
    </message>
    <message>
        <source>%1 — %2 × %3 px — %4</source>
        <translation>%1 — %2 × %3 px — %4</translation>
    </message>
    <message>
        <source>Load the radiograph to mark it.</source>
        <translation>Das Röntgenbild laden, um es zu markieren.</translation>
    </message>
    <message>
        <source>Wheel: zoom — drag: pan — double-click: whole image.</source>
        <translation>Mausrad: zoomen — ziehen: verschieben — Doppelklick: ganzes Bild.</translation>
    </message>
    <message>
        <source>Calibrate: click one end of the %1 mm marker.</source>
        <translation>Kalibrieren: ein Ende des Markers (%1 mm) anklicken.</translation>
    </message>
    <message>
        <source>Calibrate: click the other end of the marker.</source>
        <translation>Kalibrieren: das andere Ende des Markers anklicken.</translation>
    </message>
    <message>
        <source>Click the first corner of the &lt;b&gt;%1&lt;/b&gt;.</source>
        <translation>Die erste Ecke anklicken: &lt;b&gt;%1&lt;/b&gt;.</translation>
    </message>
    <message>
        <source>Click the other corner of the &lt;b&gt;%1&lt;/b&gt;.</source>
        <translation>Die andere Ecke anklicken: &lt;b&gt;%1&lt;/b&gt;.</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>right</source>
        <translation>rechts</translation>
    </message>
    <message>
        <source>left</source>
        <translation>links</translation>
    </message>
    <message>
        <source>kyphosis</source>
        <translation>Kyphose</translation>
    </message>
    <message>
        <source>lordosis</source>
        <translation>Lordose</translation>
    </message>
    <message>
        <source>AP</source>
        <translation>a.-p.</translation>
    </message>
    <message>
        <source>Lateral</source>
        <translation>Seitlich</translation>
    </message>
    <message>
        <source>%1–%2</source>
        <translation>%1–%2</translation>
    </message>
    <message>
        <source>Load both an AP and a lateral radiograph before fitting (the %1 is missing).</source>
        <translation>Vor dem Anpassen ein Röntgenbild a.-p. und ein seitliches Röntgenbild laden (das %1 fehlt).</translation>
    </message>
    <message>
        <source>The %1 is not calibrated: choose Calibrate and click both ends of a marker of known length.</source>
        <translation>Das %1 ist nicht kalibriert: „Kalibrieren“ wählen und beide Enden eines Markers bekannter Länge anklicken.</translation>
    </message>
    <message>
        <source>Too few marks for a fit: mark at least %1 vertebrae on both radiographs (%2 so far are marked on both).</source>
        <translation>Zu wenige Markierungen für eine Anpassung: mindestens %1 Wirbel auf beiden Röntgenbildern markieren (bisher sind %2 auf beiden markiert).</translation>
    </message>
    <message>
        <source>The fit failed: %1</source>
        <translation>Die Anpassung ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>No vertebra could be fitted.</source>
        <translation>Es konnte kein Wirbel angepasst werden.</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1 vertebrae fitted&lt;/b&gt; (%2 to %3); corner residual RMS %4 mm.</source>
        <translation>&lt;b&gt;%1 Wirbel angepasst&lt;/b&gt; (%2 bis %3); RMS-Restfehler der Ecken %4 mm.</translation>
    </message>
    <message>
        <source>Worst level %1 (%2 mm).</source>
        <translation>Schlechtestes Segment %1 (%2 mm).</translation>
    </message>
    <message>
        <source>Not fitted: %1.</source>
        <translation>Nicht angepasst: %1.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Fitted spine:&lt;/b&gt;</source>
        <translation>&lt;b&gt;Angepasste Wirbelsäule:&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Thoracic kyphosis T1–T12 %1°, lumbar lordosis T12–S1 %2°</source>
        <translation>Thorakale Kyphose T1–T12 %1°, lumbale Lordose T12–S1 %2°</translation>
    </message>
    <message>
        <source>Coronal curve %1–%2 (apex %3): %4° %5</source>
        <translation>Koronale Krümmung %1–%2 (Scheitel %3): %4° %5</translation>
    </message>
    <message>
        <source>Green outlines over the images: the fitted vertebrae. Apply to Patient sets the patient&apos;s curves to these.</source>
        <translation>Grüne Umrisse über den Bildern: die angepassten Wirbel. „Auf Patienten übernehmen“ setzt die Krümmungen des Patienten auf diese Werte.</translation>
    </message>
    <message>
        <source>Fitted %1 vertebrae.</source>
        <translation>%1 Wirbel angepasst.</translation>
    </message>
    <message>
        <source>Front (as the AP film)</source>
        <translation>Von vorne (wie die a.-p.-Aufnahme)</translation>
    </message>
    <message>
        <source>Side (anterior right)</source>
        <translation>Seitlich (anterior rechts)</translation>
    </message>
    <message>
        <source>green: fitted — pale: interpolated — grey: template</source>
        <translation>grün: angepasst — blass: interpoliert — grau: Vorlage</translation>
    </message>
    <message>
        <source>Fit the spine first.</source>
        <translation>Zuerst die Wirbelsäule anpassen.</translation>
    </message>
    <message>
        <source>Apply Radiograph Fit</source>
        <translation>Röntgenanpassung übernehmen</translation>
    </message>
    <message>
        <source>The fitted spine could not be applied: %1</source>
        <translation>Die angepasste Wirbelsäule konnte nicht übernommen werden: %1</translation>
    </message>
    <message>
        <source>kyphosis %1°</source>
        <translation>Kyphose %1°</translation>
    </message>
    <message>
        <source>kyphosis kept (mark T1 and T12 on both)</source>
        <translation>Kyphose beibehalten (T1 und T12 auf beiden markieren)</translation>
    </message>
    <message>
        <source>lordosis %1°</source>
        <translation>Lordose %1°</translation>
    </message>
    <message>
        <source>lordosis kept (mark T12 and S1 on both)</source>
        <translation>Lordose beibehalten (T12 und S1 auf beiden markieren)</translation>
    </message>
    <message>
        <source>curve %1–%2 %3° %4</source>
        <translation>Krümmung %1–%2 %3° %4</translation>
    </message>
    <message>
        <source>Applied to the patient (Edit ▸ Undo reverts it): %1.</source>
        <translation>Auf den Patienten übernommen (Bearbeiten ▸ Rückgängig macht es rückgängig): %1.</translation>
    </message>
</context>
<context>
    <name>spine::widgets::ResultsPanel</name>
    <message>
        <source>Load step:</source>
        <translation>Lastschritt:</translation>
    </message>
    <message>
        <source>Load step (frame) shown in the tables, plots and 3D view</source>
        <translation>In den Tabellen, Diagrammen und der 3D-Ansicht gezeigter Lastschritt (Frame)</translation>
    </message>
    <message>
        <source>Magnification:</source>
        <translation>Überhöhung:</translation>
    </message>
    <message>
        <source> ×</source>
        <translation> ×</translation>
    </message>
    <message>
        <source>Displacement magnification of the deformed spine in the 3D view</source>
        <translation>Überhöhung der Verschiebungen der verformten Wirbelsäule in der 3D-Ansicht</translation>
    </message>
    <message>
        <source>Show initial spine</source>
        <translation>Ausgangszustand zeigen</translation>
    </message>
    <message>
        <source>Draw the undeformed spine as a translucent ghost</source>
        <translation>Die unverformte Wirbelsäule (Ausgangszustand) durchscheinend zeichnen</translation>
    </message>
    <message>
        <source>Colour by displacement</source>
        <translation>Nach Verschiebung einfärben</translation>
    </message>
    <message>
        <source>Level</source>
        <translation>Segment</translation>
    </message>
    <message>
        <source>Translation X (mm)</source>
        <translation>Translation X (mm)</translation>
    </message>
    <message>
        <source>Translation Y (mm)</source>
        <translation>Translation Y (mm)</translation>
    </message>
    <message>
        <source>Translation Z (mm)</source>
        <translation>Translation Z (mm)</translation>
    </message>
    <message>
        <source>Rotation X (°)</source>
        <translation>Rotation X (°)</translation>
    </message>
    <message>
        <source>Rotation Y (°)</source>
        <translation>Rotation Y (°)</translation>
    </message>
    <message>
        <source>Rotation Z (°)</source>
        <translation>Rotation Z (°)</translation>
    </message>
    <message>
        <source>|Translation| (mm)</source>
        <translation>|Translation| (mm)</translation>
    </message>
    <message>
        <source>Disc</source>
        <translation>Bandscheibe</translation>
    </message>
    <message>
        <source>Axial force (N)</source>
        <translation>Axialkraft (N)</translation>
    </message>
    <message>
        <source>Shear anterior (N)</source>
        <translation>Scherkraft anterior (N)</translation>
    </message>
    <message>
        <source>Shear lateral (N)</source>
        <translation>Scherkraft lateral (N)</translation>
    </message>
    <message>
        <source>Flexion moment (N·m)</source>
        <translation>Flexionsmoment (N·m)</translation>
    </message>
    <message>
        <source>Lateral bending moment (N·m)</source>
        <translation>Seitneigungsmoment (N·m)</translation>
    </message>
    <message>
        <source>Torsion (N·m)</source>
        <translation>Torsion (N·m)</translation>
    </message>
    <message>
        <source>Constrained level</source>
        <translation>Gehaltenes Segment</translation>
    </message>
    <message>
        <source>Force X (N)</source>
        <translation>Kraft X (N)</translation>
    </message>
    <message>
        <source>Force Y (N)</source>
        <translation>Kraft Y (N)</translation>
    </message>
    <message>
        <source>Force Z (N)</source>
        <translation>Kraft Z (N)</translation>
    </message>
    <message>
        <source>Moment X (N·m)</source>
        <translation>Moment X (N·m)</translation>
    </message>
    <message>
        <source>Moment Y (N·m)</source>
        <translation>Moment Y (N·m)</translation>
    </message>
    <message>
        <source>Moment Z (N·m)</source>
        <translation>Moment Z (N·m)</translation>
    </message>
    <message>
        <source>Export Table as CSV…</source>
        <translation>Tabelle als CSV exportieren…</translation>
    </message>
    <message>
        <source>Vertebrae</source>
        <translation>Wirbel</translation>
    </message>
    <message>
        <source>Motion of each body centre from the initial state (world axes: X anterior, Y superior, Z right; rotation vector).</source>
        <translation>Bewegung jeder Wirbelkörpermitte gegenüber dem Ausgangszustand (Weltachsen: X anterior, Y kranial, Z rechts; Rotationsvektor).</translation>
    </message>
    <message>
        <source>Discs</source>
        <translation>Bandscheiben</translation>
    </message>
    <message>
        <source>Section forces at mid-height in the disc frame (axial: tension positive, compression negative; flexion moment positive in extension).</source>
        <translation>Schnittkräfte auf mittlerer Höhe im Koordinatensystem der Bandscheibe (axial: Zug positiv, Druck negativ; Flexionsmoment positiv bei Extension).</translation>
    </message>
    <message>
        <source>Reactions</source>
        <translation>Reaktionskräfte</translation>
    </message>
    <message>
        <source>Force and moment on the spine from each support (world axes).</source>
        <translation>Kraft und Moment jedes Auflagers auf die Wirbelsäule (Weltachsen).</translation>
    </message>
    <message>
        <source>Component:</source>
        <translation>Komponente:</translation>
    </message>
    <message>
        <source>X (anterior)</source>
        <translation>X (anterior)</translation>
    </message>
    <message>
        <source>Y (superior)</source>
        <translation>Y (kranial)</translation>
    </message>
    <message>
        <source>Z (right)</source>
        <translation>Z (rechts)</translation>
    </message>
    <message>
        <source>Magnitude</source>
        <translation>Betrag</translation>
    </message>
    <message>
        <source>Vertebrae:</source>
        <translation>Wirbel:</translation>
    </message>
    <message>
        <source>Export Plot…</source>
        <translation>Diagramm exportieren…</translation>
    </message>
    <message>
        <source>Translation vs force</source>
        <translation>Translation über Kraft</translation>
    </message>
    <message>
        <source>Disc forces</source>
        <translation>Bandscheibenkräfte</translation>
    </message>
    <message>
        <source>No results: solve a load case to see the spine&apos;s response.</source>
        <translation>Keine Ergebnisse: Einen Lastfall lösen, um die Antwort der Wirbelsäule zu sehen.</translation>
    </message>
    <message>
        <source>Converged: %1 load increments, %2 Newton iterations, final residual %3 N.</source>
        <translation>Konvergiert: %1 Lastinkremente, %2 Newton-Iterationen, End-Residuum %3 N.</translation>
    </message>
    <message>
        <source>Solve failed: %1 The frames up to the failure are shown.</source>
        <translation>Berechnung fehlgeschlagen: %1 Die Schritte bis zum Fehlschlag werden gezeigt.</translation>
    </message>
    <message>
        <source>Applied force (N)</source>
        <translation>Aufgebrachte Kraft (N)</translation>
    </message>
    <message>
        <source>Applied moment (N·m)</source>
        <translation>Aufgebrachtes Moment (N·m)</translation>
    </message>
    <message>
        <source>Load (% of the case)</source>
        <translation>Last (% des Lastfalls)</translation>
    </message>
    <message>
        <source>Step %1 of %2: load scale %3 %</source>
        <translation>Schritt %1 von %2: Lastfaktor %3 %</translation>
    </message>
    <message>
        <source>, applied force %1 N</source>
        <translation>, aufgebrachte Kraft %1 N</translation>
    </message>
    <message>
        <source>, applied moment %1 N·m</source>
        <translation>, aufgebrachtes Moment %1 N·m</translation>
    </message>
    <message>
        <source>, time %1 s</source>
        <translation>, Zeit %1 s</translation>
    </message>
    <message>
        <source>Translation %1 of the chosen vertebrae versus the applied load</source>
        <translation>Translation %1 der gewählten Wirbel über der aufgebrachten Last</translation>
    </message>
    <message>
        <source>Translation %1 (mm)</source>
        <translation>Translation %1 (mm)</translation>
    </message>
    <message>
        <source>Shown step</source>
        <translation>Gezeigter Schritt</translation>
    </message>
    <message>
        <source>Disc axial force (compression negative)</source>
        <translation>Axialkraft der Bandscheiben (Druck negativ)</translation>
    </message>
    <message>
        <source>&quot;%1&quot; already exists and was not overwritten.</source>
        <translation>„%1“ existiert bereits und wurde nicht überschrieben.</translation>
    </message>
    <message>
        <source>Could not write &quot;%1&quot;: %2</source>
        <translation>„%1“ konnte nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>&quot;%1&quot;: plots are exported as PNG (.png) or SVG (.svg).</source>
        <translation>„%1“: Diagramme werden als PNG (.png) oder SVG (.svg) exportiert.</translation>
    </message>
    <message>
        <source>SpineLab results plot</source>
        <translation>SpineLab-Ergebnisdiagramm</translation>
    </message>
    <message>
        <source>Could not write &quot;%1&quot;.</source>
        <translation>„%1“ konnte nicht geschrieben werden.</translation>
    </message>
    <message>
        <source>Export Table as CSV</source>
        <translation>Tabelle als CSV exportieren</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <source>Export Table</source>
        <translation>Tabelle exportieren</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>PNG-Bild (*.png)</translation>
    </message>
    <message>
        <source>Export Plot</source>
        <translation>Diagramm exportieren</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>PNG-Bild (*.png);;SVG-Zeichnung (*.svg)</translation>
    </message>
</context>
<context>
    <name>spine::widgets::ScanImportDialog</name>
    <message>
        <source>metres</source>
        <translation>Meter</translation>
    </message>
    <message>
        <source>millimetres</source>
        <translation>Millimeter</translation>
    </message>
    <message>
        <source>centimetres</source>
        <translation>Zentimeter</translation>
    </message>
    <message>
        <source>inches</source>
        <translation>Zoll</translation>
    </message>
    <message>
        <source>Import Scanned Vertebra</source>
        <translation>Gescannten Wirbel importieren</translation>
    </message>
    <message>
        <source>STL, OBJ, PLY, OFF or any other surface format</source>
        <translation>STL, OBJ, PLY, OFF oder ein anderes Oberflächenformat</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Scanned Vertebra Surface</source>
        <translation>Gescannte Wirbeloberfläche</translation>
    </message>
    <message>
        <source>Surfaces (*.stl *.obj *.ply *.off *.3ds *.dae *.fbx *.gltf *.glb);;All files (*)</source>
        <translation>Oberflächen (*.stl *.obj *.ply *.off *.3ds *.dae *.fbx *.gltf *.glb);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>&amp;File:</source>
        <translation>&amp;Datei:</translation>
    </message>
    <message>
        <source>&amp;Level:</source>
        <translation>&amp;Segment:</translation>
    </message>
    <message>
        <source>Detect from the size</source>
        <translation>Aus der Größe erkennen</translation>
    </message>
    <message>
        <source>File &amp;units:</source>
        <translation>&amp;Einheiten der Datei:</translation>
    </message>
    <message>
        <source>Read the file to see its size and units.</source>
        <translation>Die Datei einlesen, um ihre Größe und Einheiten zu sehen.</translation>
    </message>
    <message>
        <source>1. &amp;Read and Check</source>
        <translation>1. Einlesen und &amp;prüfen</translation>
    </message>
    <message>
        <source>2. &amp;Register onto Level</source>
        <translation>2. Auf Segment &amp;registrieren</translation>
    </message>
    <message>
        <source>File check and repair</source>
        <translation>Dateiprüfung und Reparatur</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>Registration and landmarks</source>
        <translation>Registrierung und Landmarken</translation>
    </message>
    <message>
        <source>Dimension</source>
        <translation>Maß</translation>
    </message>
    <message>
        <source>Template</source>
        <translation>Vorlage</translation>
    </message>
    <message>
        <source>From the scan</source>
        <translation>Aus dem Scan</translation>
    </message>
    <message>
        <source>&amp;Apply to Level</source>
        <translation>Auf Segment ü&amp;bernehmen</translation>
    </message>
    <message>
        <source>Choose a file first.</source>
        <translation>Zuerst eine Datei wählen.</translation>
    </message>
    <message>
        <source>Detected &lt;b&gt;%1&lt;/b&gt; from the size: bounding-box diagonal %2 file units = %3 mm. If that is wrong, choose the units above.</source>
        <translation>Aus der Größe erkannt: &lt;b&gt;%1&lt;/b&gt;; Diagonale des umschließenden Quaders %2 Dateieinheiten = %3 mm. Falls das falsch ist, oben die Einheiten wählen.</translation>
    </message>
    <message>
        <source>Read as &lt;b&gt;%1&lt;/b&gt; (chosen): bounding-box diagonal %2 file units = %3 mm.</source>
        <translation>Gelesen in &lt;b&gt;%1&lt;/b&gt; (gewählt): Diagonale des umschließenden Quaders %2 Dateieinheiten = %3 mm.</translation>
    </message>
    <message>
        <source>Units: not determined.</source>
        <translation>Einheiten: nicht bestimmt.</translation>
    </message>
    <message>
        <source>The file is refused: %1</source>
        <translation>Die Datei wird abgelehnt: %1</translation>
    </message>
    <message>
        <source>Its size fits no vertebra in metres or millimetres: choose the units above.</source>
        <translation>Ihre Größe passt weder in Metern noch in Millimetern zu einem Wirbel: oben die Einheiten wählen.</translation>
    </message>
    <message>
        <source>Read as %1, the surface is %2 mm across; a vertebra measures %3–%4 mm. Choose the units the file was written in.</source>
        <translation>In %1 gelesen, misst die Oberfläche %2 mm; ein Wirbel misst %3–%4 mm. Die Einheiten wählen, in denen die Datei geschrieben wurde.</translation>
    </message>
    <message>
        <source>The file is a usable surface.</source>
        <translation>Die Datei ist eine verwendbare Oberfläche.</translation>
    </message>
    <message>
        <source>Unknown level %1.</source>
        <translation>Unbekanntes Segment %1.</translation>
    </message>
    <message>
        <source>Registration failed: %1</source>
        <translation>Registrierung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>The scan is refused for %1: %2</source>
        <translation>Der Scan wird für %1 abgelehnt: %2</translation>
    </message>
    <message>
        <source>%1 %2 mm</source>
        <translation>%1 %2 mm</translation>
    </message>
    <message>
        <source>%1 not found</source>
        <translation>%1 nicht gefunden</translation>
    </message>
    <message>
        <source>Registered onto %1: surface RMS %2 mm after %3 ICP iterations (%4 % of the points used). Landmarks moved from the template: %5.</source>
        <translation>Auf %1 registriert: Oberflächen-RMS %2 mm nach %3 ICP-Iterationen (%4 % der Punkte verwendet). Gegenüber der Vorlage verschobene Landmarken: %5.</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>The scan&apos;s landmarks match the template: nothing to change.</source>
        <translation>Die Landmarken des Scans stimmen mit der Vorlage überein: nichts zu ändern.</translation>
    </message>
    <message numerus="yes">
        <source>%n dimension(s) of %1 from the scan.</source>
        <translation>
            <numerusform>%n Maß von %1 aus dem Scan.</numerusform>
            <numerusform>%n Maße von %1 aus dem Scan.</numerusform>
        </translation>
    </message>
    <message>
        <source>Register the scan first.</source>
        <translation>Zuerst den Scan registrieren.</translation>
    </message>
    <message>
        <source>Scanned %1 (%2)</source>
        <translation>Gescannt: %1 (%2)</translation>
    </message>
    <message>
        <source>The scan&apos;s dimensions could not be applied to %1: %2</source>
        <translation>Die Maße des Scans konnten nicht auf %1 übernommen werden: %2</translation>
    </message>
    <message>
        <source>the file changed after it was read: read and register it again</source>
        <translation>Die Datei hat sich nach dem Einlesen geändert: erneut einlesen und registrieren</translation>
    </message>
    <message>
        <source>The scan could not be applied to %1: %2</source>
        <translation>Der Scan konnte nicht auf %1 übernommen werden: %2</translation>
    </message>
    <message>
        <source>Applied the scan to %1: the level now has the scan&apos;s dimensions and the 3D view draws the scanned surface (Edit ▸ Undo reverts it).</source>
        <translation>Scan auf %1 übernommen: Das Segment hat jetzt die Maße des Scans, und die 3D-Ansicht stellt die gescannte Oberfläche dar (Bearbeiten ▸ Rückgängig macht dies rückgängig).</translation>
    </message>
</context>
<context>
    <name>spine::widgets::SpineView</name>
    <message>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <source>S</source>
        <translation>K</translation>
    </message>
    <message>
        <source>R</source>
        <translation>R</translation>
    </message>
    <message>
        <source>A  upper endplate centre</source>
        <translation>A  Mitte der oberen Deckplatte</translation>
    </message>
    <message>
        <source>B  lower endplate centre</source>
        <translation>B  Mitte der unteren Deckplatte</translation>
    </message>
    <message>
        <source>C  left transverse process tip</source>
        <translation>C  Spitze des linken Querfortsatzes</translation>
    </message>
    <message>
        <source>D  right transverse process tip</source>
        <translation>D  Spitze des rechten Querfortsatzes</translation>
    </message>
    <message>
        <source>E  spinous process tip</source>
        <translation>E  Spitze des Dornfortsatzes</translation>
    </message>
    <message>
        <source>Sacrum</source>
        <translation>Kreuzbein</translation>
    </message>
    <message>
        <source>The 3D view could not be rendered.</source>
        <translation>Die 3D-Ansicht konnte nicht gerendert werden.</translation>
    </message>
    <message>
        <source>Could not write &quot;%1&quot;: %2</source>
        <translation>„%1“ konnte nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>Displacement
(mm)</source>
        <translation>Verschiebung
(mm)</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>N·m</source>
        <translation>N·m</translation>
    </message>
    <message>
        <source>%1 (scan)</source>
        <translation>%1 (Scan)</translation>
    </message>
</context>
<context>
    <name>spine::widgets::VtkViewWidget</name>
    <message>
        <source>No OpenGL context could be created for the 3D view.</source>
        <translation>Für die 3D-Ansicht konnte kein OpenGL-Kontext erzeugt werden.</translation>
    </message>
    <message>
        <source>The 3D view needs OpenGL %1.%2 or newer, but only OpenGL %3%4.%5 is available.</source>
        <translation>Die 3D-Ansicht benötigt OpenGL %1.%2 oder neuer, verfügbar ist aber nur OpenGL %3%4.%5.</translation>
    </message>
</context>
</TS>
