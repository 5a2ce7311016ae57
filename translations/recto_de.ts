<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>AddFolioCommand</name>
    <message>
        <source>Add folio %1</source>
        <translation>Blatt %1 hinzufügen</translation>
    </message>
    <message>
        <source>Cannot add folio %1</source>
        <translation>Blatt %1 kann nicht hinzugefügt werden</translation>
    </message>
    <message>
        <source>Cannot undo adding folio %1</source>
        <translation>Hinzufügen von Folio %1 kann nicht rückgängig gemacht werden</translation>
    </message>
</context>
<context>
    <name>EditFolioCommand</name>
    <message>
        <source>Edit folio %1</source>
        <translation>Blatt %1 bearbeiten</translation>
    </message>
    <message>
        <source>Cannot change folio %1</source>
        <translation>Blatt %1 kann nicht geändert werden</translation>
    </message>
</context>
<context>
    <name>SideJob</name>
    <message>
        <source>Reconstruction</source>
        <translation>Rekonstruktion</translation>
    </message>
    <message>
        <source>Quality assessment</source>
        <translation>Qualitätsprüfung</translation>
    </message>
    <message>
        <source>Restoration</source>
        <translation>Restaurierung</translation>
    </message>
    <message>
        <source>running</source>
        <translation>läuft</translation>
    </message>
    <message>
        <source>done</source>
        <translation>fertig</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>fehlgeschlagen</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
</context>
<context>
    <name>SideStatus</name>
    <message>
        <source>not captured</source>
        <translation>nicht aufgenommen</translation>
    </message>
    <message>
        <source>images captured</source>
        <translation>Bilder aufgenommen</translation>
    </message>
    <message>
        <source>reconstructed</source>
        <translation>rekonstruiert</translation>
    </message>
    <message>
        <source>QA passed</source>
        <translation>QS bestanden</translation>
    </message>
    <message>
        <source>QA failed</source>
        <translation>QS nicht bestanden</translation>
    </message>
    <message>
        <source>restored</source>
        <translation>restauriert</translation>
    </message>
    <message>
        <source>exported</source>
        <translation>exportiert</translation>
    </message>
    <message>
        <source>recto</source>
        <translation>recto</translation>
    </message>
    <message>
        <source>verso</source>
        <translation>verso</translation>
    </message>
    <message>
        <source>overview</source>
        <translation>Übersicht</translation>
    </message>
    <message>
        <source>close-up</source>
        <translation>Nahaufnahme</translation>
    </message>
    <message>
        <source>macro</source>
        <translation>Makro</translation>
    </message>
    <message>
        <source>success</source>
        <translation>Erfolg</translation>
    </message>
    <message>
        <source>partial</source>
        <translation>teilweise</translation>
    </message>
    <message>
        <source>failure</source>
        <translation>Fehlschlag</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Digitise and virtually restore damaged parchment books.</source>
        <translation>Beschädigte Pergamentbücher digitalisieren und virtuell restaurieren.</translation>
    </message>
    <message>
        <source>Write the QA report REPORT.html as a one-page PDF to the file given as the argument, then exit without opening a window.</source>
        <translation>Den QS-Bericht REPORT.html als einseitiges PDF in die als Argument angegebene Datei schreiben und ohne Fenster beenden.</translation>
    </message>
    <message>
        <source>Book folder (NAME.recto) to open, or with --report-pdf the PDF to write.</source>
        <translation>Zu öffnender Buchordner (NAME.recto), oder mit --report-pdf das zu schreibende PDF.</translation>
    </message>
</context>
<context>
    <name>recto::ui::CatalogueDock</name>
    <message>
        <source>Catalogue</source>
        <translation>Katalog</translation>
    </message>
    <message>
        <source>Filter folios and sides…</source>
        <translation>Blätter und Seiten filtern…</translation>
    </message>
    <message>
        <source>Add folio…</source>
        <translation>Blatt hinzufügen…</translation>
    </message>
    <message>
        <source>Open side</source>
        <translation>Seite öffnen</translation>
    </message>
    <message>
        <source>Import images…</source>
        <translation>Bilder importieren…</translation>
    </message>
    <message>
        <source>Expand all</source>
        <translation>Alle ausklappen</translation>
    </message>
    <message>
        <source>Collapse all</source>
        <translation>Alle einklappen</translation>
    </message>
</context>
<context>
    <name>recto::ui::CatalogueModel</name>
    <message>
        <source>(no group)</source>
        <translation>(ohne Gruppe)</translation>
    </message>
    <message numerus="yes">
        <source>%1: %2, %n image(s)</source>
        <translation>
            <numerusform>%1: %2, %n Bild</numerusform>
            <numerusform>%1: %2, %n Bilder</numerusform>
        </translation>
    </message>
    <message>
        <source>blank</source>
        <translation>leer</translation>
    </message>
    <message numerus="yes">
        <source>%n folio(s)</source>
        <translation>
            <numerusform>%n Blatt</numerusform>
            <numerusform>%n Blätter</numerusform>
        </translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Images</source>
        <translation>Bilder</translation>
    </message>
</context>
<context>
    <name>recto::ui::ImageView</name>
    <message>
        <source>Zoom In</source>
        <translation>Vergrößern</translation>
    </message>
    <message>
        <source>Zoom Out</source>
        <translation>Verkleinern</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Einpassen</translation>
    </message>
    <message>
        <source>No image</source>
        <translation>Kein Bild</translation>
    </message>
</context>
<context>
    <name>recto::ui::ImportController</name>
    <message>
        <source>Importing images into %1…</source>
        <translation>Bilder werden in %1 importiert…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Import images</source>
        <translation>Bilder importieren</translation>
    </message>
    <message>
        <source>Cancelling after the current file…</source>
        <translation>Abbruch nach der aktuellen Datei…</translation>
    </message>
    <message>
        <source>Import into %1 failed</source>
        <translation>Import in %1 fehlgeschlagen</translation>
    </message>
    <message numerus="yes">
        <source>%n image(s) imported into %1.</source>
        <translation>
            <numerusform>%n Bild in %1 importiert.</numerusform>
            <numerusform>%n Bilder in %1 importiert.</numerusform>
        </translation>
    </message>
    <message>
        <source>The import was cancelled.</source>
        <translation>Der Import wurde abgebrochen.</translation>
    </message>
    <message numerus="yes">
        <source>%n duplicate(s) skipped, </source>
        <translation>
            <numerusform>%n Duplikat übersprungen, </numerusform>
            <numerusform>%n Duplikate übersprungen, </numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) rejected.</source>
        <translation>
            <numerusform>%n Datei abgelehnt.</numerusform>
            <numerusform>%n Dateien abgelehnt.</numerusform>
        </translation>
    </message>
    <message>
        <source>Rejected %1: %2</source>
        <translation>Abgelehnt %1: %2</translation>
    </message>
    <message>
        <source>Duplicate %1: %2</source>
        <translation>Duplikat %1: %2</translation>
    </message>
    <message>
        <source>Import finished</source>
        <translation>Import abgeschlossen</translation>
    </message>
</context>
<context>
    <name>recto::ui::JobsDock</name>
    <message>
        <source>Jobs</source>
        <translation>Aufträge</translation>
    </message>
    <message>
        <source>Clear finished</source>
        <translation>Beendete entfernen</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Seite</translation>
    </message>
    <message>
        <source>Job</source>
        <translation>Auftrag</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Progress</source>
        <translation>Fortschritt</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>Elapsed</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Stop this job at its next check</source>
        <translation>Diesen Auftrag bei der nächsten Prüfung anhalten</translation>
    </message>
    <message>
        <source>cancelling…</source>
        <translation>wird abgebrochen…</translation>
    </message>
</context>
<context>
    <name>recto::ui::LogDock</name>
    <message>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <source>Warnings and errors appear here.</source>
        <translation>Warnungen und Fehler erscheinen hier.</translation>
    </message>
    <message>
        <source>Debug</source>
        <translation>Debug</translation>
    </message>
    <message>
        <source>Info</source>
        <translation>Info</translation>
    </message>
    <message>
        <source>Warning</source>
        <translation>Warnung</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
</context>
<context>
    <name>recto::ui::MainWindow</name>
    <message>
        <source>Recto</source>
        <translation>Recto</translation>
    </message>
    <message>
        <source>&amp;New Book…</source>
        <translation>&amp;Neues Buch…</translation>
    </message>
    <message>
        <source>&amp;Open Book…</source>
        <translation>Buch ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>&amp;Close Book</source>
        <translation>Buch &amp;schließen</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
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
        <source>Add &amp;Folio…</source>
        <translation>&amp;Blatt hinzufügen…</translation>
    </message>
    <message>
        <source>&amp;Import Images…</source>
        <translation>Bilder &amp;importieren…</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Einstellungen…</translation>
    </message>
    <message>
        <source>&amp;Refresh</source>
        <translation>&amp;Aktualisieren</translation>
    </message>
    <message>
        <source>&amp;Tile Windows</source>
        <translation>Fenster &amp;nebeneinander</translation>
    </message>
    <message>
        <source>Show Windows as Ta&amp;bs</source>
        <translation>Fenster als &amp;Reiter zeigen</translation>
    </message>
    <message>
        <source>&amp;About Recto</source>
        <translation>Ü&amp;ber Recto</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>Recent &amp;Books</source>
        <translation>&amp;Zuletzt geöffnete Bücher</translation>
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
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>No recent books</source>
        <translation>Keine zuletzt geöffneten Bücher</translation>
    </message>
    <message>
        <source>Clear List</source>
        <translation>Liste leeren</translation>
    </message>
    <message>
        <source>%1 — Recto</source>
        <translation>%1 — Recto</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <source>Cannot open %1</source>
        <translation>%1 kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Cannot create %1</source>
        <translation>%1 kann nicht angelegt werden</translation>
    </message>
    <message>
        <source>Import images into %1</source>
        <translation>Bilder in %1 importieren</translation>
    </message>
    <message>
        <source>Photographs (*.jpg *.jpeg *.tif *.tiff *.png *.cr2 *.cr3 *.nef *.arw *.dng);;All files (*)</source>
        <translation>Fotografien (*.jpg *.jpeg *.tif *.tiff *.png *.cr2 *.cr3 *.nef *.arw *.dng);;Alle Dateien (*)</translation>
    </message>
    <message numerus="yes">
        <source>Imported %n image(s) into %1</source>
        <translation>
            <numerusform>%n Bild in %1 importiert</numerusform>
            <numerusform>%n Bilder in %1 importiert</numerusform>
        </translation>
    </message>
    <message>
        <source>Import into %1 failed</source>
        <translation>Import in %1 fehlgeschlagen</translation>
    </message>
    <message>
        <source>folio %1</source>
        <translation>Blatt %1</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>&amp;Rückgängig: %1</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>&amp;Wiederholen: %1</translation>
    </message>
    <message>
        <source>No book open</source>
        <translation>Kein Buch geöffnet</translation>
    </message>
    <message numerus="yes">
        <source>%n folio(s)</source>
        <translation>
            <numerusform>%n Blatt</numerusform>
            <numerusform>%n Blätter</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n side(s)</source>
        <translation>
            <numerusform>%n Seite</numerusform>
            <numerusform>%n Seiten</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n image(s)</source>
        <translation>
            <numerusform>%n Bild</numerusform>
            <numerusform>%n Bilder</numerusform>
        </translation>
    </message>
    <message>
        <source>Open book (a NAME.recto folder)</source>
        <translation>Buch öffnen (ein Ordner NAME.recto)</translation>
    </message>
    <message>
        <source>Add folio</source>
        <translation>Blatt hinzufügen</translation>
    </message>
    <message>
        <source>Label of the new folio (letters, digits, &apos;.&apos;, &apos;-&apos;, &apos;_&apos;):</source>
        <translation>Bezeichnung des neuen Blatts (Buchstaben, Ziffern, &apos;.&apos;, &apos;-&apos;, &apos;_&apos;):</translation>
    </message>
    <message>
        <source>Select a side in the Catalogue to import images into it.</source>
        <translation>Wählen Sie im Katalog eine Seite aus, um Bilder in sie zu importieren.</translation>
    </message>
    <message>
        <source>About Recto</source>
        <translation>Über Recto</translation>
    </message>
    <message>
        <source>&lt;b&gt;Recto %1&lt;/b&gt;&lt;p&gt;Digitising and virtually restoring damaged parchment books.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Recto %1&lt;/b&gt;&lt;p&gt;Digitalisierung und virtuelle Restaurierung beschädigter Pergamentbücher.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Import running</source>
        <translation>Import läuft</translation>
    </message>
    <message>
        <source>An import is still running. Stop it after the current file and quit?</source>
        <translation>Ein Import läuft noch. Nach der aktuellen Datei anhalten und beenden?</translation>
    </message>
    <message>
        <source>Open &amp;Mesh…</source>
        <translation>&amp;Netz öffnen…</translation>
    </message>
    <message>
        <source>Cannot open mesh %1</source>
        <translation>Netz %1 kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Open Mesh</source>
        <translation>Netz öffnen</translation>
    </message>
    <message>
        <source>Meshes (*.ply *.obj *.off);;All files (*)</source>
        <translation>Netze (*.ply *.obj *.off);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Open &amp;Quality Report…</source>
        <translation>&amp;Qualitätsbericht öffnen…</translation>
    </message>
    <message>
        <source>&amp;Reconstruct</source>
        <translation>&amp;Rekonstruieren</translation>
    </message>
    <message>
        <source>Assess &amp;Quality</source>
        <translation>&amp;Qualität prüfen</translation>
    </message>
    <message>
        <source>Re&amp;store (automatic constraints)</source>
        <translation>Res&amp;taurieren (automatische Vorgaben)</translation>
    </message>
    <message>
        <source>Reconstruct the selected side from its photographs (minutes)</source>
        <translation>Die gewählte Seite aus ihren Fotos rekonstruieren (Minuten)</translation>
    </message>
    <message>
        <source>Effective DPI and anisotropy of the side&apos;s newest reconstruction</source>
        <translation>Effektive DPI und Anisotropie der neuesten Rekonstruktion der Seite</translation>
    </message>
    <message>
        <source>Flatten the side&apos;s newest reconstruction using its writing</source>
        <translation>Die neueste Rekonstruktion der Seite anhand ihrer Schrift glätten</translation>
    </message>
    <message>
        <source>&amp;Side</source>
        <translation>&amp;Seite</translation>
    </message>
    <message>
        <source>Select a side in the Catalogue first.</source>
        <translation>Wählen Sie zuerst eine Seite im Katalog.</translation>
    </message>
    <message>
        <source>A job is already running on this side.</source>
        <translation>Für diese Seite läuft bereits ein Auftrag.</translation>
    </message>
    <message>
        <source>%1 of %2 started</source>
        <translation>%1 von %2 gestartet</translation>
    </message>
    <message>
        <source>%1 of %2: %3</source>
        <translation>%1 von %2: %3</translation>
    </message>
    <message>
        <source>Cannot open the quality report in %1</source>
        <translation>Der Qualitätsbericht in %1 kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Open a quality report folder (with quality.json)</source>
        <translation>Ordner eines Qualitätsberichts öffnen (mit quality.json)</translation>
    </message>
    <message>
        <source>Cannot show %1</source>
        <translation>%1 kann nicht angezeigt werden</translation>
    </message>
    <message>
        <source>The image could not be decoded; the file is at %1.</source>
        <translation>Das Bild konnte nicht dekodiert werden; die Datei liegt unter %1.</translation>
    </message>
    <message>
        <source>%1 (shown at %2 × %3 pixels)</source>
        <translation>%1 (angezeigt mit %2 × %3 Pixeln)</translation>
    </message>
    <message>
        <source>Jobs running</source>
        <translation>Aufträge laufen</translation>
    </message>
    <message numerus="yes">
        <source>%n job(s) still running. Cancel them and quit?</source>
        <translation>
            <numerusform>%n Auftrag läuft noch. Abbrechen und beenden?</numerusform>
            <numerusform>%n Aufträge laufen noch. Abbrechen und beenden?</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>recto::ui::MeshViewer</name>
    <message>
        <source>Colour by:</source>
        <translation>Färben nach:</translation>
    </message>
    <message>
        <source>Drag to turn, right-drag to pan, wheel to zoom, R to reset</source>
        <translation>Ziehen zum Drehen, rechts ziehen zum Verschieben, Mausrad zum Zoomen, R zum Zurücksetzen</translation>
    </message>
    <message>
        <source>Shaded</source>
        <translation>Schattiert</translation>
    </message>
    <message>
        <source>Texture</source>
        <translation>Textur</translation>
    </message>
    <message>
        <source>%1: %2 (dark blue) to %3 (pale yellow); grey = unseen</source>
        <translation>%1: %2 (dunkelblau) bis %3 (hellgelb); grau = nicht gesehen</translation>
    </message>
    <message>
        <source>Cameras</source>
        <translation>Kameras</translation>
    </message>
    <message>
        <source>Show the cameras of the reconstruction as lines along their viewing directions (C)</source>
        <translation>Die Kameras der Rekonstruktion als Linien entlang ihrer Blickrichtung zeigen (C)</translation>
    </message>
    <message>
        <source>The 3D view needs a display with OpenGL (platform: %1).</source>
        <translation>Die 3D-Ansicht braucht eine Anzeige mit OpenGL (Plattform: %1).</translation>
    </message>
</context>
<context>
    <name>recto::ui::NewBookDialog</name>
    <message>
        <source>New book</source>
        <translation>Neues Buch</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>e.g. GreatParchmentBook</source>
        <translation>z. B. GreatParchmentBook</translation>
    </message>
    <message>
        <source>e.g. The Great Parchment Book</source>
        <translation>z. B. The Great Parchment Book</translation>
    </message>
    <message>
        <source>e.g. London Metropolitan Archives</source>
        <translation>z. B. London Metropolitan Archives</translation>
    </message>
    <message>
        <source>e.g. CLA/008/EM/02/01/001</source>
        <translation>z. B. CLA/008/EM/02/01/001</translation>
    </message>
    <message>
        <source>Location:</source>
        <translation>Speicherort:</translation>
    </message>
    <message>
        <source>Folder name:</source>
        <translation>Ordnername:</translation>
    </message>
    <message>
        <source>Title:</source>
        <translation>Titel:</translation>
    </message>
    <message>
        <source>Institution:</source>
        <translation>Institution:</translation>
    </message>
    <message>
        <source>Shelfmark:</source>
        <translation>Signatur:</translation>
    </message>
    <message>
        <source>Create</source>
        <translation>Anlegen</translation>
    </message>
    <message>
        <source>Where to create the book</source>
        <translation>Wo das Buch angelegt wird</translation>
    </message>
    <message>
        <source>Enter a name for the book&apos;s folder.</source>
        <translation>Geben Sie einen Namen für den Buchordner ein.</translation>
    </message>
    <message>
        <source>The location is not a folder.</source>
        <translation>Der Speicherort ist kein Ordner.</translation>
    </message>
    <message>
        <source>%1 exists already.</source>
        <translation>%1 existiert bereits.</translation>
    </message>
    <message>
        <source>Creates %1</source>
        <translation>Legt %1 an</translation>
    </message>
</context>
<context>
    <name>recto::ui::ParadataDock</name>
    <message>
        <source>Paradata</source>
        <translation>Paradaten</translation>
    </message>
    <message>
        <source>Filter events…</source>
        <translation>Ereignisse filtern…</translation>
    </message>
    <message>
        <source>Events of the whole book</source>
        <translation>Ereignisse des ganzen Buchs</translation>
    </message>
    <message>
        <source>Events of %1</source>
        <translation>Ereignisse von %1</translation>
    </message>
</context>
<context>
    <name>recto::ui::ParadataModel</name>
    <message>
        <source>Type</source>
        <translation>Typ</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>Agent</source>
        <translation>Agent</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Meldung</translation>
    </message>
</context>
<context>
    <name>recto::ui::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>Systemsprache</translation>
    </message>
    <message>
        <source>The language changes the next time Recto starts.</source>
        <translation>Die Sprache wird beim nächsten Start von Recto übernommen.</translation>
    </message>
    <message>
        <source>Language:</source>
        <translation>Sprache:</translation>
    </message>
</context>
<context>
    <name>recto::ui::PropertiesDock</name>
    <message>
        <source>Properties</source>
        <translation>Eigenschaften</translation>
    </message>
    <message>
        <source>Observations on the damage…</source>
        <translation>Beobachtungen zum Schaden…</translation>
    </message>
    <message>
        <source>Folio</source>
        <translation>Blatt</translation>
    </message>
    <message>
        <source>Label:</source>
        <translation>Bezeichnung:</translation>
    </message>
    <message>
        <source>Group:</source>
        <translation>Gruppe:</translation>
    </message>
    <message>
        <source>Position:</source>
        <translation>Position:</translation>
    </message>
    <message>
        <source>Damage assessment</source>
        <translation>Schadensbewertung</translation>
    </message>
    <message>
        <source>Planar distortion:</source>
        <translation>Planare Verformung:</translation>
    </message>
    <message>
        <source>Shrinking:</source>
        <translation>Schrumpfung:</translation>
    </message>
    <message>
        <source>Tears:</source>
        <translation>Risse:</translation>
    </message>
    <message>
        <source>Calcite:</source>
        <translation>Kalzit:</translation>
    </message>
    <message>
        <source>Ink loss:</source>
        <translation>Tintenverlust:</translation>
    </message>
    <message>
        <source>Gelatinisation:</source>
        <translation>Gelatinisierung:</translation>
    </message>
    <message>
        <source>Notes:</source>
        <translation>Notizen:</translation>
    </message>
    <message>
        <source>G0 — none</source>
        <translation>G0 — keine</translation>
    </message>
    <message>
        <source>G1 — slight</source>
        <translation>G1 — gering</translation>
    </message>
    <message>
        <source>G2 — moderate</source>
        <translation>G2 — mittel</translation>
    </message>
    <message>
        <source>G3 — severe</source>
        <translation>G3 — stark</translation>
    </message>
    <message>
        <source>0 — none</source>
        <translation>0 — keine</translation>
    </message>
    <message>
        <source>1 — slight</source>
        <translation>1 — gering</translation>
    </message>
    <message>
        <source>2 — moderate</source>
        <translation>2 — mittel</translation>
    </message>
    <message>
        <source>3 — severe</source>
        <translation>3 — stark</translation>
    </message>
    <message>
        <source>Folio %1</source>
        <translation>Blatt %1</translation>
    </message>
    <message numerus="yes">
        <source>%1: %2, %n image(s)</source>
        <translation>
            <numerusform>%1: %2, %n Bild</numerusform>
            <numerusform>%1: %2, %n Bilder</numerusform>
        </translation>
    </message>
    <message>
        <source>No folio selected</source>
        <translation>Kein Blatt ausgewählt</translation>
    </message>
    <message>
        <source>Select a folio or side in the Catalogue.</source>
        <translation>Wählen Sie im Katalog ein Blatt oder eine Seite aus.</translation>
    </message>
</context>
<context>
    <name>recto::ui::QualityView</name>
    <message>
        <source>Export PDF…</source>
        <translation>PDF exportieren…</translation>
    </message>
    <message>
        <source>Print report.html as one A4 page</source>
        <translation>report.html als eine A4-Seite drucken</translation>
    </message>
    <message>
        <source>Where</source>
        <translation>Wo</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>Fläche</translation>
    </message>
    <message>
        <source>Mean DPI</source>
        <translation>Mittlere DPI</translation>
    </message>
    <message>
        <source>Unseen</source>
        <translation>Ungesehen</translation>
    </message>
    <message>
        <source>Quality report %1</source>
        <translation>Qualitätsbericht %1</translation>
    </message>
    <message>
        <source>%1 DPI</source>
        <translation>%1 DPI</translation>
    </message>
    <message>
        <source>PASS (ideal)</source>
        <translation>BESTANDEN (ideal)</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>BESTANDEN</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>NICHT BESTANDEN</translation>
    </message>
    <message>
        <source>A side passes when at least %1 of its area is sampled at %2 or more; it is ideal at %3.</source>
        <translation>Eine Seite besteht, wenn mindestens %1 ihrer Fläche mit %2 oder mehr erfasst ist; ideal ist sie bei %3.</translation>
    </message>
    <message>
        <source>Area at ≥ %1:</source>
        <translation>Fläche mit ≥ %1:</translation>
    </message>
    <message>
        <source>5th percentile:</source>
        <translation>5. Perzentil:</translation>
    </message>
    <message>
        <source>Median:</source>
        <translation>Median:</translation>
    </message>
    <message>
        <source>Median anisotropy:</source>
        <translation>Median der Anisotropie:</translation>
    </message>
    <message>
        <source>Sheet area:</source>
        <translation>Blattfläche:</translation>
    </message>
    <message>
        <source>%1 cm², of which %2 cm² seen by no camera</source>
        <translation>%1 cm², davon %2 cm² von keiner Kamera gesehen</translation>
    </message>
    <message>
        <source>Sheet area by effective DPI</source>
        <translation>Blattfläche nach effektiver DPI</translation>
    </message>
    <message>
        <source>effective DPI (the last bar holds all above)</source>
        <translation>effektive DPI (der letzte Balken enthält alles darüber)</translation>
    </message>
    <message>
        <source>minimum %1</source>
        <translation>Minimum %1</translation>
    </message>
    <message>
        <source>ideal %1</source>
        <translation>Ideal %1</translation>
    </message>
    <message>
        <source>Sheet area by anisotropy</source>
        <translation>Blattfläche nach Anisotropie</translation>
    </message>
    <message>
        <source>anisotropy (1 = square pixels on the sheet; the last bar holds all above)</source>
        <translation>Anisotropie (1 = quadratische Pixel auf dem Blatt; der letzte Balken enthält alles darüber)</translation>
    </message>
    <message>
        <source>Regions below %1 (retake close-ups there):</source>
        <translation>Bereiche unter %1 (dort Nahaufnahmen wiederholen):</translation>
    </message>
    <message>
        <source>No region of the sheet is below the minimum.</source>
        <translation>Kein Bereich des Blatts liegt unter dem Minimum.</translation>
    </message>
    <message>
        <source>%1 cm²</source>
        <translation>%1 cm²</translation>
    </message>
    <message>
        <source>share of the sheet&apos;s area</source>
        <translation>Anteil an der Blattfläche</translation>
    </message>
    <message>
        <source>% of area</source>
        <translation>% der Fläche</translation>
    </message>
    <message>
        <source>Export QA report as PDF</source>
        <translation>QS-Bericht als PDF exportieren</translation>
    </message>
    <message>
        <source>PDF documents (*.pdf)</source>
        <translation>PDF-Dokumente (*.pdf)</translation>
    </message>
    <message>
        <source>Cannot export %1</source>
        <translation>%1 kann nicht exportiert werden</translation>
    </message>
</context>
<context>
    <name>recto::ui::SideJobsController</name>
    <message>
        <source>%1 of %2</source>
        <translation>%1 von %2</translation>
    </message>
    <message>
        <source>%1 failed</source>
        <translation>%1 fehlgeschlagen</translation>
    </message>
</context>
<context>
    <name>recto::ui::SideView</name>
    <message>
        <source>Select an image to preview it.</source>
        <translation>Wählen Sie ein Bild für die Vorschau aus.</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Datei:</translation>
    </message>
    <message>
        <source>Role:</source>
        <translation>Rolle:</translation>
    </message>
    <message>
        <source>Size:</source>
        <translation>Größe:</translation>
    </message>
    <message>
        <source>Camera:</source>
        <translation>Kamera:</translation>
    </message>
    <message>
        <source>Lens:</source>
        <translation>Objektiv:</translation>
    </message>
    <message>
        <source>Focal length:</source>
        <translation>Brennweite:</translation>
    </message>
    <message>
        <source>Exposure:</source>
        <translation>Belichtung:</translation>
    </message>
    <message>
        <source>ISO:</source>
        <translation>ISO:</translation>
    </message>
    <message>
        <source>Taken:</source>
        <translation>Aufgenommen:</translation>
    </message>
    <message>
        <source>SHA-256:</source>
        <translation>SHA-256:</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Bild</translation>
    </message>
    <message>
        <source>%1 — folio %2 %3</source>
        <translation>%1 — Blatt %2 %3</translation>
    </message>
    <message numerus="yes">
        <source>%1 · %2 · %n image(s) — drop image files here to import them.</source>
        <translation>
            <numerusform>%1 · %2 · %n Bild — Bilddateien hierher ziehen, um sie zu importieren.</numerusform>
            <numerusform>%1 · %2 · %n Bilder — Bilddateien hierher ziehen, um sie zu importieren.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 × %2 px, %3, %4</source>
        <translation>%1 × %2 px, %3, %4</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>Loading preview…</source>
        <translation>Vorschau wird geladen…</translation>
    </message>
    <message>
        <source>No preview: %1</source>
        <translation>Keine Vorschau: %1</translation>
    </message>
</context>
<context>
    <name>recto::ui::ThumbnailModel</name>
    <message>
        <source>%1
%2 × %3 px, %4, %5</source>
        <translation>%1
%2 × %3 px, %4, %5</translation>
    </message>
    <message>
        <source>No thumbnail: %1</source>
        <translation>Keine Miniatur: %1</translation>
    </message>
</context>
</TS>
