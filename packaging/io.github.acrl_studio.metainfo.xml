<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream description of ACRL Studio, installed as
     /usr/share/metainfo/io.github.acrl_studio.metainfo.xml -->
<component type="desktop-application">
  <id>io.github.acrl_studio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>ACRL Studio</name>
  <summary>Interactive actor-critic reinforcement learning user studies</summary>
  <description>
    <p>
      ACRL Studio runs user studies in which an actor-critic agent learns to move a simulated
      Nao robot's left elbow so that it mirrors the right elbow, while a participant takes part
      in two ways: their wrist flexion, picked up by a Myo EMG armband over Bluetooth LE, is the
      agent's control signal, and they press REWARD and PUNISH buttons to shape it.
    </p>
    <p>Features:</p>
    <ul>
      <li>Counterbalanced studies with a consent workflow and a study database</li>
      <li>Live plots of the arm's angles, the EMG signal and the reward</li>
      <li>Offline review of sessions with the figures and statistics of Mathewson and Pilarski
        (2017)</li>
      <li>A command-line tool, acrl-cli, for headless batches, sweeps, reports and power
        analyses by simulation</li>
    </ul>
  </description>
  <launchable type="desktop-id">io.github.acrl_studio.desktop</launchable>
  <icon type="stock">acrl-studio</icon>
  <categories>
    <category>Science</category>
    <category>ArtificialIntelligence</category>
    <category>Robotics</category>
  </categories>
  <provides>
    <binary>acrl-studio</binary>
    <binary>acrl-cli</binary>
  </provides>
  <releases>
    <release version="0.1.0" date="2026-12-23"/>
  </releases>
  <content_rating type="oars-1.1"/>
</component>
