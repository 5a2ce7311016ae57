<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.recto.Recto</id>
  <name>Recto</name>
  <summary>Digitise and virtually restore damaged parchment books</summary>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <description>
    <p>Recto keeps a book-level catalogue of folios, sides and master photographs, captures each
    side with a hand-held camera, reconstructs it as a textured 3D mesh, checks its resolution
    against archival standards and restores the flat page.</p>
  </description>
  <launchable type="desktop-id">recto.desktop</launchable>
  <provides><binary>recto</binary><binary>recto-cli</binary></provides>
</component>
