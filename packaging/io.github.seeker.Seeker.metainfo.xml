<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.seeker.Seeker</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>Seeker</name>
  <summary>UAV search mission planner with a DDPG agent and a Dijkstra benchmark</summary>
  <description>
    <p>Seeker lets an operator draw a cluttered map, place the zone where mobile targets start and
    the zone they head for, train (or load) a DDPG policy that must find and visit every target
    without hitting anything, and compare it with a Dijkstra planner that knows everything.
    Results are kept in SQLite and can be exported.</p>
  </description>
  <launchable type="desktop-id">seeker.desktop</launchable>
  <provides>
    <binary>seeker</binary>
    <binary>seeker-cli</binary>
  </provides>
  <categories>
    <category>Science</category>
  </categories>
  <releases>
    <release version="@PROJECT_VERSION@" date="2026-12-13"/>
  </releases>
</component>
