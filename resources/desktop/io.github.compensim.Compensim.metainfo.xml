<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.compensim.Compensim</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>compensim</name>
  <summary>Accuracy studies of magnetic compensation methods</summary>
  <summary xml:lang="uk">Дослідження точності методів магнітної компенсації</summary>
  <summary xml:lang="ru">Исследования точности методов магнитной компенсации</summary>
  <description>
    <p>
      compensim tells navigation-instrument engineers how accurately a method can compensate a
      sensor's errors, and which measurement plan makes it most accurate. Its first method finds
      the Earth's magnetic field components aboard a ferromagnetic carrier with a rotating
      additional ferromagnetic mass and a reference-field source.
    </p>
    <p>
      It runs Monte Carlo studies of the published three-stage algorithm and of better
      estimators, sweeps plan parameters, computes the accuracy limit (Cramér–Rao bound), splits
      the error into a budget by source and searches for the best plan — interactively or
      headless into a report.
    </p>
  </description>
  <launchable type="desktop-id">io.github.compensim.Compensim.desktop</launchable>
  <provides>
    <binary>compensim</binary>
    <binary>compensim-cli</binary>
    <binary>compensim-report</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="@PROJECT_VERSION@" date="2026-12-14"/>
  </releases>
</component>
