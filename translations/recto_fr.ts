<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR">
<context>
    <name>AddFolioCommand</name>
    <message>
        <source>Add folio %1</source>
        <translation>Ajouter le folio %1</translation>
    </message>
    <message>
        <source>Cannot add folio %1</source>
        <translation>Impossible d’ajouter le folio %1</translation>
    </message>
    <message>
        <source>Cannot undo adding folio %1</source>
        <translation>Impossible d’annuler l’ajout du folio %1</translation>
    </message>
</context>
<context>
    <name>EditFolioCommand</name>
    <message>
        <source>Edit folio %1</source>
        <translation>Modifier le folio %1</translation>
    </message>
    <message>
        <source>Cannot change folio %1</source>
        <translation>Impossible de modifier le folio %1</translation>
    </message>
</context>
<context>
    <name>SideJob</name>
    <message>
        <source>Reconstruction</source>
        <translation>Reconstruction</translation>
    </message>
    <message>
        <source>Quality assessment</source>
        <translation>Évaluation de la qualité</translation>
    </message>
    <message>
        <source>Restoration</source>
        <translation>Restauration</translation>
    </message>
    <message>
        <source>running</source>
        <translation>en cours</translation>
    </message>
    <message>
        <source>done</source>
        <translation>terminé</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>échoué</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>annulé</translation>
    </message>
</context>
<context>
    <name>SideStatus</name>
    <message>
        <source>not captured</source>
        <translation>non photographié</translation>
    </message>
    <message>
        <source>images captured</source>
        <translation>images prises</translation>
    </message>
    <message>
        <source>reconstructed</source>
        <translation>reconstruit</translation>
    </message>
    <message>
        <source>QA passed</source>
        <translation>CQ réussi</translation>
    </message>
    <message>
        <source>QA failed</source>
        <translation>CQ échoué</translation>
    </message>
    <message>
        <source>restored</source>
        <translation>restauré</translation>
    </message>
    <message>
        <source>exported</source>
        <translation>exporté</translation>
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
        <translation>vue d’ensemble</translation>
    </message>
    <message>
        <source>close-up</source>
        <translation>gros plan</translation>
    </message>
    <message>
        <source>macro</source>
        <translation>macro</translation>
    </message>
    <message>
        <source>success</source>
        <translation>succès</translation>
    </message>
    <message>
        <source>partial</source>
        <translation>partiel</translation>
    </message>
    <message>
        <source>failure</source>
        <translation>échec</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Digitise and virtually restore damaged parchment books.</source>
        <translation>Numériser et restaurer virtuellement des livres de parchemin endommagés.</translation>
    </message>
    <message>
        <source>Write the QA report REPORT.html as a one-page PDF to the file given as the argument, then exit without opening a window.</source>
        <translation>Écrire le rapport qualité REPORT.html en PDF d’une page dans le fichier donné en argument, puis quitter sans ouvrir de fenêtre.</translation>
    </message>
    <message>
        <source>Book folder (NAME.recto) to open, or with --report-pdf the PDF to write.</source>
        <translation>Dossier du livre (NOM.recto) à ouvrir, ou avec --report-pdf le PDF à écrire.</translation>
    </message>
</context>
<context>
    <name>recto::ui::CatalogueDock</name>
    <message>
        <source>Catalogue</source>
        <translation>Catalogue</translation>
    </message>
    <message>
        <source>Filter folios and sides…</source>
        <translation>Filtrer les folios et les faces…</translation>
    </message>
    <message>
        <source>Add folio…</source>
        <translation>Ajouter un folio…</translation>
    </message>
    <message>
        <source>Open side</source>
        <translation>Ouvrir la face</translation>
    </message>
    <message>
        <source>Import images…</source>
        <translation>Importer des images…</translation>
    </message>
    <message>
        <source>Expand all</source>
        <translation>Tout déplier</translation>
    </message>
    <message>
        <source>Collapse all</source>
        <translation>Tout replier</translation>
    </message>
</context>
<context>
    <name>recto::ui::CatalogueModel</name>
    <message>
        <source>(no group)</source>
        <translation>(sans groupe)</translation>
    </message>
    <message numerus="yes">
        <source>%1: %2, %n image(s)</source>
        <translation>
            <numerusform>%1 : %2, %n image</numerusform>
            <numerusform>%1 : %2, %n images</numerusform>
        </translation>
    </message>
    <message>
        <source>blank</source>
        <translation>vierge</translation>
    </message>
    <message numerus="yes">
        <source>%n folio(s)</source>
        <translation>
            <numerusform>%n folio</numerusform>
            <numerusform>%n folios</numerusform>
        </translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nom</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>État</translation>
    </message>
    <message>
        <source>Images</source>
        <translation>Images</translation>
    </message>
</context>
<context>
    <name>recto::ui::ImageView</name>
    <message>
        <source>Zoom In</source>
        <translation>Zoom avant</translation>
    </message>
    <message>
        <source>Zoom Out</source>
        <translation>Zoom arrière</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Ajuster</translation>
    </message>
    <message>
        <source>No image</source>
        <translation>Aucune image</translation>
    </message>
</context>
<context>
    <name>recto::ui::ImportController</name>
    <message>
        <source>Importing images into %1…</source>
        <translation>Importation des images dans %1…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Import images</source>
        <translation>Importer des images</translation>
    </message>
    <message>
        <source>Cancelling after the current file…</source>
        <translation>Annulation après le fichier en cours…</translation>
    </message>
    <message>
        <source>Import into %1 failed</source>
        <translation>Échec de l’importation dans %1</translation>
    </message>
    <message numerus="yes">
        <source>%n image(s) imported into %1.</source>
        <translation>
            <numerusform>%n image importée dans %1.</numerusform>
            <numerusform>%n images importées dans %1.</numerusform>
        </translation>
    </message>
    <message>
        <source>The import was cancelled.</source>
        <translation>L’importation a été annulée.</translation>
    </message>
    <message numerus="yes">
        <source>%n duplicate(s) skipped, </source>
        <translation>
            <numerusform>%n doublon ignoré, </numerusform>
            <numerusform>%n doublons ignorés, </numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) rejected.</source>
        <translation>
            <numerusform>%n fichier refusé.</numerusform>
            <numerusform>%n fichiers refusés.</numerusform>
        </translation>
    </message>
    <message>
        <source>Rejected %1: %2</source>
        <translation>Refusé %1 : %2</translation>
    </message>
    <message>
        <source>Duplicate %1: %2</source>
        <translation>Doublon %1 : %2</translation>
    </message>
    <message>
        <source>Import finished</source>
        <translation>Importation terminée</translation>
    </message>
</context>
<context>
    <name>recto::ui::JobsDock</name>
    <message>
        <source>Jobs</source>
        <translation>Tâches</translation>
    </message>
    <message>
        <source>Clear finished</source>
        <translation>Effacer les terminées</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Face</translation>
    </message>
    <message>
        <source>Job</source>
        <translation>Tâche</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>État</translation>
    </message>
    <message>
        <source>Progress</source>
        <translation>Progression</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Étape</translation>
    </message>
    <message>
        <source>Elapsed</source>
        <translation>Durée</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Stop this job at its next check</source>
        <translation>Arrêter cette tâche à sa prochaine vérification</translation>
    </message>
    <message>
        <source>cancelling…</source>
        <translation>annulation…</translation>
    </message>
</context>
<context>
    <name>recto::ui::LogDock</name>
    <message>
        <source>Log</source>
        <translation>Journal</translation>
    </message>
    <message>
        <source>Warnings and errors appear here.</source>
        <translation>Les avertissements et erreurs s’affichent ici.</translation>
    </message>
    <message>
        <source>Debug</source>
        <translation>Débogage</translation>
    </message>
    <message>
        <source>Info</source>
        <translation>Info</translation>
    </message>
    <message>
        <source>Warning</source>
        <translation>Avertissement</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Erreur</translation>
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
        <translation>&amp;Nouveau livre…</translation>
    </message>
    <message>
        <source>&amp;Open Book…</source>
        <translation>&amp;Ouvrir un livre…</translation>
    </message>
    <message>
        <source>&amp;Close Book</source>
        <translation>&amp;Fermer le livre</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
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
        <source>Add &amp;Folio…</source>
        <translation>Ajouter un &amp;folio…</translation>
    </message>
    <message>
        <source>&amp;Import Images…</source>
        <translation>&amp;Importer des images…</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Préférences…</translation>
    </message>
    <message>
        <source>&amp;Refresh</source>
        <translation>&amp;Actualiser</translation>
    </message>
    <message>
        <source>&amp;Tile Windows</source>
        <translation>&amp;Mosaïque</translation>
    </message>
    <message>
        <source>Show Windows as Ta&amp;bs</source>
        <translation>Afficher les fenêtres en &amp;onglets</translation>
    </message>
    <message>
        <source>&amp;About Recto</source>
        <translation>À &amp;propos de Recto</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <source>Recent &amp;Books</source>
        <translation>Livres &amp;récents</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>É&amp;dition</translation>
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
        <source>No recent books</source>
        <translation>Aucun livre récent</translation>
    </message>
    <message>
        <source>Clear List</source>
        <translation>Vider la liste</translation>
    </message>
    <message>
        <source>%1 — Recto</source>
        <translation>%1 — Recto</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 ouvert</translation>
    </message>
    <message>
        <source>Cannot open %1</source>
        <translation>Impossible d’ouvrir %1</translation>
    </message>
    <message>
        <source>Cannot create %1</source>
        <translation>Impossible de créer %1</translation>
    </message>
    <message>
        <source>Import images into %1</source>
        <translation>Importer des images dans %1</translation>
    </message>
    <message>
        <source>Photographs (*.jpg *.jpeg *.tif *.tiff *.png *.cr2 *.cr3 *.nef *.arw *.dng);;All files (*)</source>
        <translation>Photographies (*.jpg *.jpeg *.tif *.tiff *.png *.cr2 *.cr3 *.nef *.arw *.dng);;Tous les fichiers (*)</translation>
    </message>
    <message numerus="yes">
        <source>Imported %n image(s) into %1</source>
        <translation>
            <numerusform>%n image importée dans %1</numerusform>
            <numerusform>%n images importées dans %1</numerusform>
        </translation>
    </message>
    <message>
        <source>Import into %1 failed</source>
        <translation>Échec de l’importation dans %1</translation>
    </message>
    <message>
        <source>folio %1</source>
        <translation>folio %1</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>&amp;Annuler : %1</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>&amp;Rétablir : %1</translation>
    </message>
    <message>
        <source>No book open</source>
        <translation>Aucun livre ouvert</translation>
    </message>
    <message numerus="yes">
        <source>%n folio(s)</source>
        <translation>
            <numerusform>%n folio</numerusform>
            <numerusform>%n folios</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n side(s)</source>
        <translation>
            <numerusform>%n face</numerusform>
            <numerusform>%n faces</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n image(s)</source>
        <translation>
            <numerusform>%n image</numerusform>
            <numerusform>%n images</numerusform>
        </translation>
    </message>
    <message>
        <source>Open book (a NAME.recto folder)</source>
        <translation>Ouvrir un livre (un dossier NOM.recto)</translation>
    </message>
    <message>
        <source>Add folio</source>
        <translation>Ajouter un folio</translation>
    </message>
    <message>
        <source>Label of the new folio (letters, digits, &apos;.&apos;, &apos;-&apos;, &apos;_&apos;):</source>
        <translation>Cote du nouveau folio (lettres, chiffres, &apos;.&apos;, &apos;-&apos;, &apos;_&apos;) :</translation>
    </message>
    <message>
        <source>Select a side in the Catalogue to import images into it.</source>
        <translation>Sélectionnez une face dans le catalogue pour y importer des images.</translation>
    </message>
    <message>
        <source>About Recto</source>
        <translation>À propos de Recto</translation>
    </message>
    <message>
        <source>&lt;b&gt;Recto %1&lt;/b&gt;&lt;p&gt;Digitising and virtually restoring damaged parchment books.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Recto %1&lt;/b&gt;&lt;p&gt;Numérisation et restauration virtuelle de livres de parchemin endommagés.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Import running</source>
        <translation>Importation en cours</translation>
    </message>
    <message>
        <source>An import is still running. Stop it after the current file and quit?</source>
        <translation>Une importation est en cours. L’arrêter après le fichier en cours et quitter ?</translation>
    </message>
    <message>
        <source>Open &amp;Mesh…</source>
        <translation>Ouvrir un &amp;maillage…</translation>
    </message>
    <message>
        <source>Cannot open mesh %1</source>
        <translation>Impossible d’ouvrir le maillage %1</translation>
    </message>
    <message>
        <source>Open Mesh</source>
        <translation>Ouvrir un maillage</translation>
    </message>
    <message>
        <source>Meshes (*.ply *.obj *.off);;All files (*)</source>
        <translation>Maillages (*.ply *.obj *.off);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Open &amp;Quality Report…</source>
        <translation>Ouvrir un rapport &amp;qualité…</translation>
    </message>
    <message>
        <source>&amp;Reconstruct</source>
        <translation>&amp;Reconstruire</translation>
    </message>
    <message>
        <source>Assess &amp;Quality</source>
        <translation>Évaluer la &amp;qualité</translation>
    </message>
    <message>
        <source>Re&amp;store (automatic constraints)</source>
        <translation>Res&amp;taurer (contraintes automatiques)</translation>
    </message>
    <message>
        <source>Reconstruct the selected side from its photographs (minutes)</source>
        <translation>Reconstruire la face choisie à partir de ses photos (quelques minutes)</translation>
    </message>
    <message>
        <source>Effective DPI and anisotropy of the side&apos;s newest reconstruction</source>
        <translation>DPI effectifs et anisotropie de la reconstruction la plus récente de la face</translation>
    </message>
    <message>
        <source>Flatten the side&apos;s newest reconstruction using its writing</source>
        <translation>Aplanir la reconstruction la plus récente de la face d’après son écriture</translation>
    </message>
    <message>
        <source>&amp;Side</source>
        <translation>Fa&amp;ce</translation>
    </message>
    <message>
        <source>Select a side in the Catalogue first.</source>
        <translation>Choisissez d’abord une face dans le catalogue.</translation>
    </message>
    <message>
        <source>A job is already running on this side.</source>
        <translation>Une tâche est déjà en cours sur cette face.</translation>
    </message>
    <message>
        <source>%1 of %2 started</source>
        <translation>%1 de %2 lancée</translation>
    </message>
    <message>
        <source>%1 of %2: %3</source>
        <translation>%1 de %2 : %3</translation>
    </message>
    <message>
        <source>Cannot open the quality report in %1</source>
        <translation>Impossible d’ouvrir le rapport qualité dans %1</translation>
    </message>
    <message>
        <source>Open a quality report folder (with quality.json)</source>
        <translation>Ouvrir le dossier d’un rapport qualité (avec quality.json)</translation>
    </message>
    <message>
        <source>Cannot show %1</source>
        <translation>Impossible d’afficher %1</translation>
    </message>
    <message>
        <source>The image could not be decoded; the file is at %1.</source>
        <translation>L’image n’a pas pu être décodée ; le fichier se trouve à %1.</translation>
    </message>
    <message>
        <source>%1 (shown at %2 × %3 pixels)</source>
        <translation>%1 (affichée en %2 × %3 pixels)</translation>
    </message>
    <message>
        <source>Jobs running</source>
        <translation>Tâches en cours</translation>
    </message>
    <message numerus="yes">
        <source>%n job(s) still running. Cancel them and quit?</source>
        <translation>
            <numerusform>%n tâche encore en cours. L’annuler et quitter ?</numerusform>
            <numerusform>%n tâches encore en cours. Les annuler et quitter ?</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>recto::ui::MeshViewer</name>
    <message>
        <source>Colour by:</source>
        <translation>Colorer selon :</translation>
    </message>
    <message>
        <source>Drag to turn, right-drag to pan, wheel to zoom, R to reset</source>
        <translation>Glisser pour tourner, clic droit pour déplacer, molette pour zoomer, R pour réinitialiser</translation>
    </message>
    <message>
        <source>Shaded</source>
        <translation>Ombré</translation>
    </message>
    <message>
        <source>Texture</source>
        <translation>Texture</translation>
    </message>
    <message>
        <source>%1: %2 (dark blue) to %3 (pale yellow); grey = unseen</source>
        <translation>%1 : de %2 (bleu foncé) à %3 (jaune pâle) ; gris = non vu</translation>
    </message>
    <message>
        <source>Cameras</source>
        <translation>Appareils</translation>
    </message>
    <message>
        <source>Show the cameras of the reconstruction as lines along their viewing directions (C)</source>
        <translation>Montrer les appareils photo de la reconstruction par des traits le long de leur axe de visée (C)</translation>
    </message>
    <message>
        <source>The 3D view needs a display with OpenGL (platform: %1).</source>
        <translation>La vue 3D a besoin d’un affichage avec OpenGL (plate-forme : %1).</translation>
    </message>
</context>
<context>
    <name>recto::ui::NewBookDialog</name>
    <message>
        <source>New book</source>
        <translation>Nouveau livre</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Parcourir…</translation>
    </message>
    <message>
        <source>e.g. GreatParchmentBook</source>
        <translation>p. ex. GreatParchmentBook</translation>
    </message>
    <message>
        <source>e.g. The Great Parchment Book</source>
        <translation>p. ex. The Great Parchment Book</translation>
    </message>
    <message>
        <source>e.g. London Metropolitan Archives</source>
        <translation>p. ex. London Metropolitan Archives</translation>
    </message>
    <message>
        <source>e.g. CLA/008/EM/02/01/001</source>
        <translation>p. ex. CLA/008/EM/02/01/001</translation>
    </message>
    <message>
        <source>Location:</source>
        <translation>Emplacement :</translation>
    </message>
    <message>
        <source>Folder name:</source>
        <translation>Nom du dossier :</translation>
    </message>
    <message>
        <source>Title:</source>
        <translation>Titre :</translation>
    </message>
    <message>
        <source>Institution:</source>
        <translation>Institution :</translation>
    </message>
    <message>
        <source>Shelfmark:</source>
        <translation>Cote de l’ouvrage :</translation>
    </message>
    <message>
        <source>Create</source>
        <translation>Créer</translation>
    </message>
    <message>
        <source>Where to create the book</source>
        <translation>Où créer le livre</translation>
    </message>
    <message>
        <source>Enter a name for the book&apos;s folder.</source>
        <translation>Saisissez un nom pour le dossier du livre.</translation>
    </message>
    <message>
        <source>The location is not a folder.</source>
        <translation>L’emplacement n’est pas un dossier.</translation>
    </message>
    <message>
        <source>%1 exists already.</source>
        <translation>%1 existe déjà.</translation>
    </message>
    <message>
        <source>Creates %1</source>
        <translation>Crée %1</translation>
    </message>
</context>
<context>
    <name>recto::ui::ParadataDock</name>
    <message>
        <source>Paradata</source>
        <translation>Paradonnées</translation>
    </message>
    <message>
        <source>Filter events…</source>
        <translation>Filtrer les événements…</translation>
    </message>
    <message>
        <source>Events of the whole book</source>
        <translation>Événements de tout le livre</translation>
    </message>
    <message>
        <source>Events of %1</source>
        <translation>Événements de %1</translation>
    </message>
</context>
<context>
    <name>recto::ui::ParadataModel</name>
    <message>
        <source>Type</source>
        <translation>Type</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Heure</translation>
    </message>
    <message>
        <source>Agent</source>
        <translation>Agent</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Résultat</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Message</translation>
    </message>
</context>
<context>
    <name>recto::ui::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>Préférences</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>Langue du système</translation>
    </message>
    <message>
        <source>The language changes the next time Recto starts.</source>
        <translation>La langue change au prochain démarrage de Recto.</translation>
    </message>
    <message>
        <source>Language:</source>
        <translation>Langue :</translation>
    </message>
</context>
<context>
    <name>recto::ui::PropertiesDock</name>
    <message>
        <source>Properties</source>
        <translation>Propriétés</translation>
    </message>
    <message>
        <source>Observations on the damage…</source>
        <translation>Observations sur les dommages…</translation>
    </message>
    <message>
        <source>Folio</source>
        <translation>Folio</translation>
    </message>
    <message>
        <source>Label:</source>
        <translation>Cote :</translation>
    </message>
    <message>
        <source>Group:</source>
        <translation>Groupe :</translation>
    </message>
    <message>
        <source>Position:</source>
        <translation>Position :</translation>
    </message>
    <message>
        <source>Damage assessment</source>
        <translation>Évaluation des dommages</translation>
    </message>
    <message>
        <source>Planar distortion:</source>
        <translation>Déformation plane :</translation>
    </message>
    <message>
        <source>Shrinking:</source>
        <translation>Rétrécissement :</translation>
    </message>
    <message>
        <source>Tears:</source>
        <translation>Déchirures :</translation>
    </message>
    <message>
        <source>Calcite:</source>
        <translation>Calcite :</translation>
    </message>
    <message>
        <source>Ink loss:</source>
        <translation>Perte d’encre :</translation>
    </message>
    <message>
        <source>Gelatinisation:</source>
        <translation>Gélatinisation :</translation>
    </message>
    <message>
        <source>Notes:</source>
        <translation>Notes :</translation>
    </message>
    <message>
        <source>G0 — none</source>
        <translation>G0 — aucune</translation>
    </message>
    <message>
        <source>G1 — slight</source>
        <translation>G1 — légère</translation>
    </message>
    <message>
        <source>G2 — moderate</source>
        <translation>G2 — moyenne</translation>
    </message>
    <message>
        <source>G3 — severe</source>
        <translation>G3 — grave</translation>
    </message>
    <message>
        <source>0 — none</source>
        <translation>0 — aucun</translation>
    </message>
    <message>
        <source>1 — slight</source>
        <translation>1 — léger</translation>
    </message>
    <message>
        <source>2 — moderate</source>
        <translation>2 — moyen</translation>
    </message>
    <message>
        <source>3 — severe</source>
        <translation>3 — grave</translation>
    </message>
    <message>
        <source>Folio %1</source>
        <translation>Folio %1</translation>
    </message>
    <message numerus="yes">
        <source>%1: %2, %n image(s)</source>
        <translation>
            <numerusform>%1 : %2, %n image</numerusform>
            <numerusform>%1 : %2, %n images</numerusform>
        </translation>
    </message>
    <message>
        <source>No folio selected</source>
        <translation>Aucun folio sélectionné</translation>
    </message>
    <message>
        <source>Select a folio or side in the Catalogue.</source>
        <translation>Sélectionnez un folio ou une face dans le catalogue.</translation>
    </message>
</context>
<context>
    <name>recto::ui::QualityView</name>
    <message>
        <source>Export PDF…</source>
        <translation>Exporter en PDF…</translation>
    </message>
    <message>
        <source>Print report.html as one A4 page</source>
        <translation>Imprimer report.html sur une page A4</translation>
    </message>
    <message>
        <source>Where</source>
        <translation>Où</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Type</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>Surface</translation>
    </message>
    <message>
        <source>Mean DPI</source>
        <translation>DPI moyens</translation>
    </message>
    <message>
        <source>Unseen</source>
        <translation>Non vue</translation>
    </message>
    <message>
        <source>Quality report %1</source>
        <translation>Rapport qualité %1</translation>
    </message>
    <message>
        <source>%1 DPI</source>
        <translation>%1 DPI</translation>
    </message>
    <message>
        <source>PASS (ideal)</source>
        <translation>RÉUSSI (idéal)</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>RÉUSSI</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>ÉCHEC</translation>
    </message>
    <message>
        <source>A side passes when at least %1 of its area is sampled at %2 or more; it is ideal at %3.</source>
        <translation>Une face est acceptée quand au moins %1 de sa surface est échantillonnée à %2 ou plus ; elle est idéale à %3.</translation>
    </message>
    <message>
        <source>Area at ≥ %1:</source>
        <translation>Surface à ≥ %1 :</translation>
    </message>
    <message>
        <source>5th percentile:</source>
        <translation>5e centile :</translation>
    </message>
    <message>
        <source>Median:</source>
        <translation>Médiane :</translation>
    </message>
    <message>
        <source>Median anisotropy:</source>
        <translation>Anisotropie médiane :</translation>
    </message>
    <message>
        <source>Sheet area:</source>
        <translation>Surface du feuillet :</translation>
    </message>
    <message>
        <source>%1 cm², of which %2 cm² seen by no camera</source>
        <translation>%1 cm², dont %2 cm² vus par aucune caméra</translation>
    </message>
    <message>
        <source>Sheet area by effective DPI</source>
        <translation>Surface du feuillet par DPI effectifs</translation>
    </message>
    <message>
        <source>effective DPI (the last bar holds all above)</source>
        <translation>DPI effectifs (la dernière barre contient tout au-delà)</translation>
    </message>
    <message>
        <source>minimum %1</source>
        <translation>minimum %1</translation>
    </message>
    <message>
        <source>ideal %1</source>
        <translation>idéal %1</translation>
    </message>
    <message>
        <source>Sheet area by anisotropy</source>
        <translation>Surface du feuillet par anisotropie</translation>
    </message>
    <message>
        <source>anisotropy (1 = square pixels on the sheet; the last bar holds all above)</source>
        <translation>anisotropie (1 = pixels carrés sur le feuillet ; la dernière barre contient tout au-delà)</translation>
    </message>
    <message>
        <source>Regions below %1 (retake close-ups there):</source>
        <translation>Zones sous %1 (y refaire des gros plans) :</translation>
    </message>
    <message>
        <source>No region of the sheet is below the minimum.</source>
        <translation>Aucune zone du feuillet n’est sous le minimum.</translation>
    </message>
    <message>
        <source>%1 cm²</source>
        <translation>%1 cm²</translation>
    </message>
    <message>
        <source>share of the sheet&apos;s area</source>
        <translation>part de la surface du feuillet</translation>
    </message>
    <message>
        <source>% of area</source>
        <translation>% de la surface</translation>
    </message>
    <message>
        <source>Export QA report as PDF</source>
        <translation>Exporter le rapport qualité en PDF</translation>
    </message>
    <message>
        <source>PDF documents (*.pdf)</source>
        <translation>Documents PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Cannot export %1</source>
        <translation>Impossible d’exporter %1</translation>
    </message>
</context>
<context>
    <name>recto::ui::SideJobsController</name>
    <message>
        <source>%1 of %2</source>
        <translation>%1 de %2</translation>
    </message>
    <message>
        <source>%1 failed</source>
        <translation>%1 a échoué</translation>
    </message>
</context>
<context>
    <name>recto::ui::SideView</name>
    <message>
        <source>Select an image to preview it.</source>
        <translation>Sélectionnez une image pour l’afficher.</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Fichier :</translation>
    </message>
    <message>
        <source>Role:</source>
        <translation>Rôle :</translation>
    </message>
    <message>
        <source>Size:</source>
        <translation>Taille :</translation>
    </message>
    <message>
        <source>Camera:</source>
        <translation>Appareil :</translation>
    </message>
    <message>
        <source>Lens:</source>
        <translation>Objectif :</translation>
    </message>
    <message>
        <source>Focal length:</source>
        <translation>Focale :</translation>
    </message>
    <message>
        <source>Exposure:</source>
        <translation>Exposition :</translation>
    </message>
    <message>
        <source>ISO:</source>
        <translation>ISO :</translation>
    </message>
    <message>
        <source>Taken:</source>
        <translation>Prise de vue :</translation>
    </message>
    <message>
        <source>SHA-256:</source>
        <translation>SHA-256 :</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Image</translation>
    </message>
    <message>
        <source>%1 — folio %2 %3</source>
        <translation>%1 — folio %2 %3</translation>
    </message>
    <message numerus="yes">
        <source>%1 · %2 · %n image(s) — drop image files here to import them.</source>
        <translation>
            <numerusform>%1 · %2 · %n image — déposez des fichiers image ici pour les importer.</numerusform>
            <numerusform>%1 · %2 · %n images — déposez des fichiers image ici pour les importer.</numerusform>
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
        <translation>Chargement de l’aperçu…</translation>
    </message>
    <message>
        <source>No preview: %1</source>
        <translation>Pas d’aperçu : %1</translation>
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
        <translation>Pas de vignette : %1</translation>
    </message>
</context>
</TS>
