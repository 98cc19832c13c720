<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>ArmOverlay</name>
    <message>
        <source>step %1 / %2</source>
        <translation>Schritt %1 / %2</translation>
    </message>
    <message>
        <source>step %1</source>
        <translation>Schritt %1</translation>
    </message>
</context>
<context>
    <name>FeedbackKeys</name>
    <message>
        <source>%1 has no key: press one.</source>
        <translation>Für %1 ist keine Taste festgelegt: Drücken Sie eine Taste.</translation>
    </message>
    <message>
        <source>%1 cannot be the %2 key: choose one key, not Esc, Tab or a modifier alone.</source>
        <translation>%1 kann nicht die Taste für %2 sein: Wählen Sie eine einzelne Taste, nicht Esc, Tab oder eine Zusatztaste allein.</translation>
    </message>
    <message>
        <source>REWARD and PUNISH cannot share %1: neither would record a press. Choose another key for one of them.</source>
        <translation>BELOHNUNG und BESTRAFUNG können sich %1 nicht teilen: Keine der beiden würde eine Eingabe erfassen. Wählen Sie für eine von beiden eine andere Taste.</translation>
    </message>
    <message>
        <source>%1 is already the shortcut of &quot;%2&quot;: choose another key for %3.</source>
        <translation>%1 ist bereits das Tastenkürzel von „%2“: Wählen Sie eine andere Taste für %3.</translation>
    </message>
    <message>
        <source>Click a field and press one key (Ctrl, Alt or Shift may be held with it). The two buttons need different keys, and not one of the application&apos;s shortcuts (%1). Backspace returns a field to its default; Tab moves on; Esc cancels.</source>
        <translation>Klicken Sie in ein Feld und drücken Sie eine Taste (Strg, Alt oder Umschalt dürfen dabei gehalten werden). Die beiden Schaltflächen brauchen verschiedene Tasten, und keine davon darf ein Tastenkürzel der Anwendung sein (%1). Die Rücktaste setzt ein Feld auf den Standardwert zurück; Tab geht weiter; Esc bricht ab.</translation>
    </message>
    <message>
        <source>REWARD</source>
        <translation>BELOHNUNG</translation>
    </message>
    <message>
        <source>PUNISH</source>
        <translation>BESTRAFUNG</translation>
    </message>
</context>
<context>
    <name>MyoError</name>
    <message>
        <source>No error.</source>
        <translation>Kein Fehler.</translation>
    </message>
    <message>
        <source>This computer has no Bluetooth adapter.</source>
        <translation>Dieser Computer hat keinen Bluetooth-Adapter.</translation>
    </message>
    <message>
        <source>Bluetooth is switched off. Switch it on and try again.</source>
        <translation>Bluetooth ist ausgeschaltet. Schalten Sie es ein und versuchen Sie es erneut.</translation>
    </message>
    <message>
        <source>The Bluetooth adapter could not scan.</source>
        <translation>Der Bluetooth-Adapter konnte keine Gerätesuche durchführen.</translation>
    </message>
    <message>
        <source>This program may not use Bluetooth (permission denied).</source>
        <translation>Dieses Programm darf Bluetooth nicht verwenden (Zugriff verweigert).</translation>
    </message>
    <message>
        <source>No Myo armband found. Is it charged and near?</source>
        <translation>Kein Myo-Armband gefunden. Ist es geladen und in der Nähe?</translation>
    </message>
    <message>
        <source>The armband refused the connection.</source>
        <translation>Das Armband hat die Verbindung abgelehnt.</translation>
    </message>
    <message>
        <source>Connecting to the armband took too long.</source>
        <translation>Der Verbindungsaufbau zum Armband hat zu lange gedauert.</translation>
    </message>
    <message>
        <source>The device does not offer the Myo&apos;s services.</source>
        <translation>Das Gerät bietet die Myo-Dienste nicht an.</translation>
    </message>
    <message>
        <source>The armband did not confirm a command.</source>
        <translation>Das Armband hat einen Befehl nicht bestätigt.</translation>
    </message>
    <message>
        <source>The link to the armband was lost.</source>
        <translation>Die Verbindung zum Armband ist abgebrochen.</translation>
    </message>
    <message>
        <source>Unknown Bluetooth error.</source>
        <translation>Unbekannter Bluetooth-Fehler.</translation>
    </message>
</context>
<context>
    <name>PowerFigure</name>
    <message>
        <source>MAE</source>
        <translation>MAE</translation>
    </message>
    <message>
        <source>EMG error</source>
        <translation>EMG-Fehler</translation>
    </message>
    <message>
        <source>feedback count</source>
        <translation>Anzahl der Rückmeldungen</translation>
    </message>
    <message>
        <source>rewards</source>
        <translation>Belohnungen</translation>
    </message>
    <message>
        <source>Friedman C, C+F, F</source>
        <translation>Friedman C, C+F, F</translation>
    </message>
    <message>
        <source>Wilcoxon %1 vs %2</source>
        <translation>Wilcoxon %1 gegen %2</translation>
    </message>
    <message>
        <source>Power of %1 on %2, α = %3</source>
        <translation>Teststärke von %1 für %2, α = %3</translation>
    </message>
    <message>
        <source>%1 (null check)</source>
        <translation>%1 (Prüfung unter der Nullhypothese)</translation>
    </message>
    <message>
        <source>participants</source>
        <translation>Teilnehmer</translation>
    </message>
    <message>
        <source>power (fraction of studies that reject)</source>
        <translation>Teststärke (Anteil der Studien, die ablehnen)</translation>
    </message>
    <message>
        <source>95 % Wilson interval</source>
        <translation>95-%-Wilson-Intervall</translation>
    </message>
    <message>
        <source>power</source>
        <translation>Teststärke</translation>
    </message>
    <message>
        <source>power %1</source>
        <translation>Teststärke %1</translation>
    </message>
    <message>
        <source>α = %1</source>
        <translation>α = %1</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>ACRL Studio</source>
        <translation>ACRL Studio</translation>
    </message>
    <message>
        <source>ACRL Studio cannot start:
%1</source>
        <translation>ACRL Studio kann nicht starten:
%1</translation>
    </message>
</context>
<context>
    <name>StudioOptions</name>
    <message>
        <source>Interactive actor-critic RL user studies: a learning robot arm, live plots, and the participant&apos;s EMG control and REWARD/PUNISH feedback.</source>
        <translation>Nutzerstudien zu interaktivem Actor-Critic-RL: ein lernender Roboterarm, Live-Diagramme sowie EMG-Steuerung und BELOHNUNG/BESTRAFUNG-Feedback des Teilnehmers.</translation>
    </message>
    <message>
        <source>Study database file.</source>
        <translation>Datei der Studiendatenbank.</translation>
    </message>
    <message>
        <source>Condition to preselect: C, CF, F, simCF, simC.</source>
        <translation>Vorauszuwählende Bedingung: C, CF, F, simCF, simC.</translation>
    </message>
    <message>
        <source>EMG source: simulated, myo or file:PATH.</source>
        <translation>EMG-Quelle: simulated, myo oder file:PFAD.</translation>
    </message>
    <message>
        <source>Language: en, fr or de.</source>
        <translation>Sprache: en, fr oder de.</translation>
    </message>
    <message>
        <source>Seed of the first session.</source>
        <translation>Zufallsstartwert (Seed) der ersten Sitzung.</translation>
    </message>
    <message>
        <source>Parameters file (key=value or JSON).</source>
        <translation>Parameterdatei (Schlüssel=Wert oder JSON).</translation>
    </message>
    <message>
        <source>Open the participant&apos;s window.</source>
        <translation>Das Teilnehmerfenster öffnen.</translation>
    </message>
    <message>
        <source>Start the preselected session at once.</source>
        <translation>Die vorausgewählte Sitzung sofort starten.</translation>
    </message>
    <message>
        <source>Quit this many seconds after starting.</source>
        <translation>So viele Sekunden nach dem Start beenden.</translation>
    </message>
    <message>
        <source>Save the main window (with --review, the review window) to this PNG before quitting.</source>
        <translation>Das Hauptfenster (mit --review das Auswertungsfenster) vor dem Beenden in diese PNG-Datei speichern.</translation>
    </message>
    <message>
        <source>Print the step-timing summary when quitting.</source>
        <translation>Beim Beenden die Übersicht der Schrittzeiten ausgeben.</translation>
    </message>
    <message>
        <source>unknown condition &quot;%1&quot; (use one of %2)</source>
        <translation>unbekannte Bedingung „%1“ (verwenden Sie eine von: %2)</translation>
    </message>
    <message>
        <source>unknown EMG source &quot;%1&quot; (use simulated, myo or file:PATH)</source>
        <translation>unbekannte EMG-Quelle „%1“ (verwenden Sie simulated, myo oder file:PFAD)</translation>
    </message>
    <message>
        <source>unknown language &quot;%1&quot; (use en, fr or de)</source>
        <translation>unbekannte Sprache „%1“ (verwenden Sie en, fr oder de)</translation>
    </message>
    <message>
        <source>--seed wants a whole number, not &quot;%1&quot;</source>
        <translation>--seed erwartet eine ganze Zahl, nicht „%1“</translation>
    </message>
    <message>
        <source>--quit-after wants a positive number of seconds</source>
        <translation>--quit-after erwartet eine positive Anzahl Sekunden</translation>
    </message>
    <message>
        <source>Consent records file (kept apart from the study database).</source>
        <translation>Einwilligungsdatei (getrennt von der Studiendatenbank).</translation>
    </message>
    <message>
        <source>Open this study database in the review window only.</source>
        <translation>Diese Studiendatenbank nur im Auswertungsfenster öffnen.</translation>
    </message>
    <message>
        <source>Override a parameter for this start, e.g. steps=300 (repeatable).</source>
        <translation>Einen Parameter für diesen Start überschreiben, z.&#xa0;B. steps=300 (wiederholbar).</translation>
    </message>
    <message>
        <source>The consent records need a file of their own, not the study database (%1). Give --consent another file, or choose another one in Preferences.</source>
        <translation>Die Einwilligungen brauchen eine eigene Datei, nicht die Studiendatenbank (%1). Geben Sie bei --consent eine andere Datei an oder wählen Sie in den Voreinstellungen eine andere.</translation>
    </message>
    <message>
        <source>--set wants KEY=VALUE, not &quot;%1&quot;</source>
        <translation>--set erwartet SCHLÜSSEL=WERT, nicht „%1“</translation>
    </message>
    <message>
        <source>Exit status: 0 done; 1 the application could not start (a database it may not use, say); 2 a usage error; 3 steps of a run could not be saved and were lost (--quit-after on a full disk), as the message on stderr says.
</source>
        <translation>Exit-Status: 0 fertig; 1 die Anwendung konnte nicht starten (etwa wegen einer Datenbank, die sie nicht verwenden darf); 2 ein Aufruffehler; 3 Schritte eines Durchgangs konnten nicht gespeichert werden und sind verloren (--quit-after bei vollem Datenträger), wie die Meldung auf stderr sagt.
</translation>
    </message>
</context>
<context>
    <name>StudyFigures</name>
    <message>
        <source>MAE over time</source>
        <translation>MAE im Zeitverlauf</translation>
    </message>
    <message>
        <source>window (%1 steps each)</source>
        <translation>Fenster (je %1 Schritte)</translation>
    </message>
    <message>
        <source>MAE per window (rad), mean ± SD</source>
        <translation>MAE pro Fenster (rad), Mittelwert ± SD</translation>
    </message>
    <message>
        <source>threshold %1 rad</source>
        <translation>Schwelle %1 rad</translation>
    </message>
    <message>
        <source>EMG over one window</source>
        <translation>EMG über ein Fenster</translation>
    </message>
    <message>
        <source>position k in the window (steps)</source>
        <translation>Position k im Fenster (Schritte)</translation>
    </message>
    <message>
        <source>ideal EMG</source>
        <translation>ideales EMG</translation>
    </message>
    <message>
        <source>Feedback timing over the window</source>
        <translation>Zeitliche Verteilung des Feedbacks im Fenster</translation>
    </message>
    <message>
        <source>target angle (rad)</source>
        <translation>Zielwinkel (rad)</translation>
    </message>
    <message>
        <source>target angle</source>
        <translation>Zielwinkel</translation>
    </message>
    <message>
        <source>MAE (rad)</source>
        <translation>MAE (rad)</translation>
    </message>
    <message>
        <source>EMG error by condition</source>
        <translation>EMG-Fehler nach Bedingung</translation>
    </message>
    <message>
        <source>EMG error, mean |EMG − ideal| (0–1)</source>
        <translation>EMG-Fehler, Mittelwert von |EMG − ideal| (0–1)</translation>
    </message>
    <message>
        <source>presses per run</source>
        <translation>Eingaben pro Durchgang</translation>
    </message>
    <message>
        <source>condition</source>
        <translation>Bedingung</translation>
    </message>
    <message>
        <source>median, quartiles, 1.5 IQR</source>
        <translation>Median, Quartile, 1,5 IQR</translation>
    </message>
    <message>
        <source>simulated run</source>
        <translation>simulierter Durchgang</translation>
    </message>
    <message>
        <source>MAE over the last %1 steps of a run</source>
        <translation>MAE über die letzten %1 Schritte eines Durchgangs</translation>
    </message>
    <message numerus="yes">
        <source>%n participants, a colour each</source>
        <translation>
            <numerusform>%n Teilnehmer, je eine Farbe</numerusform>
            <numerusform>%n Teilnehmer, je eine Farbe</numerusform>
        </translation>
    </message>
    <message>
        <source>EMG (0–1), median and IQR over runs</source>
        <translation>EMG (0–1), Median und IQR über die Durchgänge</translation>
    </message>
    <message>
        <source>EMG (0–1), median and IQR over participants</source>
        <translation>EMG (0–1), Median und IQR über die Teilnehmenden</translation>
    </message>
    <message numerus="yes">
        <source>%1, %n runs</source>
        <translation>
            <numerusform>%1, %n Durchgang</numerusform>
            <numerusform>%1, %n Durchgänge</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1, %n participants</source>
        <translation>
            <numerusform>%1, %n Teilnehmende:r</numerusform>
            <numerusform>%1, %n Teilnehmende</numerusform>
        </translation>
    </message>
    <message>
        <source>Feedback timing: window %1 of %2 of the %3 run of %4</source>
        <translation>Zeitpunkte des Feedbacks: Fenster %1 von %2 des Durchgangs %3 von %4</translation>
    </message>
    <message>
        <source>presses per %1-step bin in a window</source>
        <translation>Eingaben je Abschnitt von %1 Schritten in einem Fenster</translation>
    </message>
    <message>
        <source>rewards in this window: %1</source>
        <translation>Belohnungen in diesem Fenster: %1</translation>
    </message>
    <message>
        <source>punishments: %1</source>
        <translation>Bestrafungen: %1</translation>
    </message>
    <message numerus="yes">
        <source>%1, mean of %n runs</source>
        <translation>
            <numerusform>%1, Mittel aus %n Durchgang</numerusform>
            <numerusform>%1, Mittel aus %n Durchgängen</numerusform>
        </translation>
    </message>
    <message>
        <source>Feedback by condition: rewards, punishments</source>
        <translation>Feedback je Bedingung: Belohnungen, Bestrafungen</translation>
    </message>
    <message>
        <source>rewards</source>
        <translation>Belohnungen</translation>
    </message>
    <message>
        <source>punishments</source>
        <translation>Bestrafungen</translation>
    </message>
    <message>
        <source>Feedback and MAE across runs</source>
        <translation>Feedback und MAE über die Durchgänge</translation>
    </message>
    <message>
        <source>Feedback and MAE across participants</source>
        <translation>Feedback und MAE über die Teilnehmenden</translation>
    </message>
    <message>
        <source>MAE over the last %1 steps (rad)</source>
        <translation>MAE über die letzten %1 Schritte (rad)</translation>
    </message>
    <message>
        <source>n = %1</source>
        <translation>n = %1</translation>
    </message>
    <message>
        <source>%1 (%2): ρ = %3, p = %4</source>
        <translation>%1 (%2): ρ = %3, p = %4</translation>
    </message>
    <message>
        <source>&lt; 0.001</source>
        <translation>&lt; 0,001</translation>
    </message>
    <message>
        <source>%1 (%2): not tested</source>
        <translation>%1 (%2): nicht getestet</translation>
    </message>
</context>
<context>
    <name>StudyLabels</name>
    <message>
        <source>Simbody physics</source>
        <translation>Simbody-Physik</translation>
    </message>
    <message>
        <source>kinematic ideal servo</source>
        <translation>idealer kinematischer Servo</translation>
    </message>
</context>
<context>
    <name>SweepFigures</name>
    <message>
        <source>MAE against %1</source>
        <translation>MAE in Abhängigkeit von %1</translation>
    </message>
    <message>
        <source>MAE (rad), median and IQR over runs</source>
        <translation>MAE (rad), Median und Interquartilsabstand über die Durchgänge</translation>
    </message>
    <message>
        <source>Median MAE (rad), %1</source>
        <translation>Median des MAE (rad), %1</translation>
    </message>
</context>
<context>
    <name>acrl::ui::AboutDialog</name>
    <message>
        <source>About ACRL Studio</source>
        <translation>Über ACRL Studio</translation>
    </message>
    <message>
        <source>&lt;h2&gt;ACRL Studio %1&lt;/h2&gt;&lt;p&gt;Interactive reinforcement-learning user studies: an actor-critic agent learns to move a simulated Nao robot&apos;s left elbow to mirror the right, from a participant&apos;s EMG control signal and their REWARD and PUNISH presses.&lt;/p&gt;&lt;p&gt;Reproduces Mathewson &amp;amp; Pilarski (2017), &lt;i&gt;Actor-Critic Reinforcement Learning with Simultaneous Human Control and Feedback&lt;/i&gt;.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;ACRL Studio %1&lt;/h2&gt;&lt;p&gt;Nutzerstudien zu interaktivem Reinforcement Learning: Ein Actor-Critic-Agent lernt, den linken Ellbogen eines simulierten Nao-Roboters spiegelbildlich zum rechten zu bewegen – anhand des EMG-Steuersignals eines Teilnehmers und seiner Eingaben über BELOHNUNG und BESTRAFUNG.&lt;/p&gt;&lt;p&gt;Reproduziert Mathewson &amp;amp; Pilarski (2017), &lt;i&gt;Actor-Critic Reinforcement Learning with Simultaneous Human Control and Feedback&lt;/i&gt;.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Built with&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;Qt %1 (Widgets, Bluetooth, SQL): LGPL-3.0&lt;/li&gt;&lt;li&gt;QCustomPlot: GPL-3.0&lt;/li&gt;&lt;li&gt;Simbody: Apache-2.0&lt;/li&gt;&lt;li&gt;Eigen: MPL-2.0&lt;/li&gt;&lt;li&gt;Mesa OSMesa: MIT&lt;/li&gt;&lt;li&gt;SQLite: public domain&lt;/li&gt;&lt;/ul&gt;&lt;h3&gt;Data&lt;/h3&gt;&lt;p&gt;The robot model&apos;s Nao V5 arm values come from the Nao V5 URDF (the ROS nao_description package).&lt;/p&gt;&lt;p&gt;The test suite ships four recordings from the myo-readings-dataset, copyright (c) 2021 Aljaž Frančič, under the MIT licence.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Erstellt mit&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;Qt %1 (Widgets, Bluetooth, SQL): LGPL-3.0&lt;/li&gt;&lt;li&gt;QCustomPlot: GPL-3.0&lt;/li&gt;&lt;li&gt;Simbody: Apache-2.0&lt;/li&gt;&lt;li&gt;Eigen: MPL-2.0&lt;/li&gt;&lt;li&gt;Mesa OSMesa: MIT&lt;/li&gt;&lt;li&gt;SQLite: gemeinfrei&lt;/li&gt;&lt;/ul&gt;&lt;h3&gt;Daten&lt;/h3&gt;&lt;p&gt;Die Armwerte des Nao V5 im Robotermodell stammen aus dem URDF des Nao V5 (ROS-Paket nao_description).&lt;/p&gt;&lt;p&gt;Die Testsuite enthält vier Aufzeichnungen aus dem myo-readings-dataset, Copyright (c) 2021 Aljaž Frančič, unter der MIT-Lizenz.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>acrl::ui::AnalysesPane</name>
    <message>
        <source>Study:</source>
        <translation>Studie:</translation>
    </message>
    <message>
        <source>Figures</source>
        <translation>Abbildungen</translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation>Statistik</translation>
    </message>
    <message>
        <source>The file holds no study to analyse.</source>
        <translation>Die Datei enthält keine auswertbare Studie.</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>Wird berechnet…</translation>
    </message>
    <message>
        <source>Computing the analyses…</source>
        <translation>Die Auswertungen werden berechnet…</translation>
    </message>
    <message>
        <source>This study cannot be analysed: %1</source>
        <translation>Diese Studie kann nicht ausgewertet werden: %1</translation>
    </message>
    <message>
        <source>Cannot be analysed</source>
        <translation>Nicht auswertbar</translation>
    </message>
    <message>
        <source>Drawing…</source>
        <translation>Wird gezeichnet…</translation>
    </message>
</context>
<context>
    <name>acrl::ui::ArmView</name>
    <message>
        <source>The arm view cannot be drawn: %1</source>
        <translation>Die Armansicht kann nicht gezeichnet werden: %1</translation>
    </message>
</context>
<context>
    <name>acrl::ui::ArmbandPage</name>
    <message>
        <source>4. Armband</source>
        <translation>4. Armband</translation>
    </message>
    <message>
        <source>For C and C+F the participant controls the robot with the Myo: in the main window&apos;s EMG source panel, scan, connect, and calibrate (5 s relaxed, then 5 s flexed). Condition F uses simulated EMG and needs no armband.</source>
        <translation>Bei C und C+F steuert der Teilnehmer den Roboter mit dem Myo: Klicken Sie im Bereich „EMG-Quelle“ des Hauptfensters nacheinander auf Suchen, Verbinden und Kalibrieren (5 s entspannt, dann 5 s gebeugt). Bedingung F verwendet simuliertes EMG und benötigt kein Armband.</translation>
    </message>
    <message>
        <source>Not a real participant signal: a simulated or recorded source is for piloting only. Choose the Myo armband for a participant.</source>
        <translation>Kein echtes Teilnehmersignal: Eine simulierte oder aufgezeichnete Quelle ist nur für Pilotversuche gedacht. Wählen Sie für einen Teilnehmer das Myo-Armband.</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>Weiter</translation>
    </message>
    <message>
        <source>The main window is set to %1, this participant&apos;s first part with their own control, so that its EMG source panel is in use.</source>
        <translation>Das Hauptfenster ist auf %1 eingestellt, den ersten Teil dieses Teilnehmers mit eigener Steuerung, damit sein Bereich „EMG-Quelle“ aktiv ist.</translation>
    </message>
    <message>
        <source>Only F is left for this participant: no armband is needed (a practice would need one).</source>
        <translation>Für diesen Teilnehmer bleibt nur F: Es wird kein Armband benötigt (eine Übung würde eines benötigen).</translation>
    </message>
</context>
<context>
    <name>acrl::ui::CommentsPage</name>
    <message>
        <source>7. Comments</source>
        <translation>7. Kommentare</translation>
    </message>
    <message>
        <source>The participant&apos;s comments on the study, in their own words (optional). Do not write names.</source>
        <translation>Die Kommentare des Teilnehmers zur Studie, in seinen eigenen Worten (optional). Notieren Sie keine Namen.</translation>
    </message>
    <message>
        <source>Save and finish</source>
        <translation>Speichern und abschließen</translation>
    </message>
    <message>
        <source>Participant&apos;s comments</source>
        <translation>Kommentare des Teilnehmers</translation>
    </message>
    <message>
        <source>In the participant&apos;s own words; never a name</source>
        <translation>In den eigenen Worten des Teilnehmers; niemals ein Name</translation>
    </message>
</context>
<context>
    <name>acrl::ui::ConsentDialog</name>
    <message>
        <source>Consent: participant %1</source>
        <translation>Einwilligung: Teilnehmer %1</translation>
    </message>
    <message>
        <source>Participant: tick each item</source>
        <translation>Teilnehmer: Bitte kreuzen Sie jeden Punkt an</translation>
    </message>
    <message>
        <source>your full name</source>
        <translation>Ihr vollständiger Name</translation>
    </message>
    <message>
        <source>Participant&apos;s name:</source>
        <translation>Name des Teilnehmers:</translation>
    </message>
    <message>
        <source>I, the experimenter, confirm that the participant read the form, asked any questions, and gave consent freely.</source>
        <translation>Ich als Versuchsleiter bestätige, dass der Teilnehmer das Formular gelesen hat, etwaige Fragen stellen konnte und freiwillig eingewilligt hat.</translation>
    </message>
    <message>
        <source>The name is kept only in the consent file, never with the study data. Form version %1.</source>
        <translation>Der Name wird nur in der Einwilligungsdatei gespeichert, niemals zusammen mit den Studiendaten. Formularversion %1.</translation>
    </message>
    <message>
        <source>Record consent</source>
        <translation>Einwilligung erfassen</translation>
    </message>
</context>
<context>
    <name>acrl::ui::ConsentPage</name>
    <message>
        <source>3. Consent</source>
        <translation>3. Einwilligung</translation>
    </message>
    <message>
        <source>Show the consent form…</source>
        <translation>Einwilligungsformular anzeigen…</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>Weiter</translation>
    </message>
    <message>
        <source>Consent recorded for %1 (form version %2).</source>
        <translation>Einwilligung für %1 erfasst (Formularversion %2).</translation>
    </message>
    <message>
        <source>No consent yet for the current form. Show the form to the participant; no run can start without it.</source>
        <translation>Für das aktuelle Formular liegt noch keine Einwilligung vor. Zeigen Sie dem Teilnehmer das Formular; ohne Einwilligung kann kein Durchgang beginnen.</translation>
    </message>
    <message>
        <source>The study&apos;s consent form cannot be read.</source>
        <translation>Das Einwilligungsformular der Studie kann nicht gelesen werden.</translation>
    </message>
</context>
<context>
    <name>acrl::ui::DonePage</name>
    <message>
        <source>8. Done</source>
        <translation>8. Fertig</translation>
    </message>
    <message>
        <source>Thank the participant. Their data is saved under their code.</source>
        <translation>Bedanken Sie sich beim Teilnehmer. Seine Daten sind unter seinem Code gespeichert.</translation>
    </message>
    <message>
        <source>Next participant</source>
        <translation>Nächster Teilnehmer</translation>
    </message>
</context>
<context>
    <name>acrl::ui::EmgSourcePanel</name>
    <message>
        <source>Simulated participant</source>
        <translation>Simulierter Teilnehmer</translation>
    </message>
    <message>
        <source>Replay a recording</source>
        <translation>Aufzeichnung wiedergeben</translation>
    </message>
    <message>
        <source>Myo armband</source>
        <translation>Myo-Armband</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Scan</source>
        <translation>Suchen</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation>Kalibrieren</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Trennen</translation>
    </message>
    <message>
        <source>Not connected.</source>
        <translation>Nicht verbunden.</translation>
    </message>
    <message>
        <source>EMG source (conditions C and C+F)</source>
        <translation>EMG-Quelle (Bedingungen C und C+F)</translation>
    </message>
    <message>
        <source>myo-readings .txt or raw-EMG .csv file</source>
        <translation>Datei: myo-readings (.txt) oder Roh-EMG (.csv)</translation>
    </message>
    <message>
        <source>EMG recording</source>
        <translation>EMG-Aufzeichnung</translation>
    </message>
    <message>
        <source>EMG recordings (*.txt *.csv);;All files (*)</source>
        <translation>EMG-Aufzeichnungen (*.txt *.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>%1  %2  (%3 dBm)</source>
        <translation>%1  %2  (%3 dBm)</translation>
    </message>
    <message numerus="yes">
        <source>%n armband(s) found.</source>
        <translation>
            <numerusform>%n Armband gefunden.</numerusform>
            <numerusform>%n Armbänder gefunden.</numerusform>
        </translation>
    </message>
    <message>
        <source>the Myo panel closed</source>
        <translation>das Myo-Bedienfeld wurde geschlossen</translation>
    </message>
    <message>
        <source>Scanning for Myo armbands…</source>
        <translation>Suche nach Myo-Armbändern…</translation>
    </message>
    <message>
        <source>Streaming.</source>
        <translation>Datenübertragung läuft.</translation>
    </message>
    <message>
        <source>Streaming. Calibrate before a session.</source>
        <translation>Datenübertragung läuft. Vor einer Sitzung kalibrieren.</translation>
    </message>
    <message>
        <source>Streaming again: resume the session (F6).</source>
        <translation>Datenübertragung läuft wieder: Sitzung fortsetzen (F6).</translation>
    </message>
    <message>
        <source>Disconnected; the armband was left as found.</source>
        <translation>Getrennt; das Armband wurde im vorgefundenen Zustand belassen.</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Verbindung mit %1 wird hergestellt…</translation>
    </message>
    <message>
        <source>the Myo was disconnected</source>
        <translation>das Myo wurde getrennt</translation>
    </message>
    <message>
        <source>Relax your forearm… %1</source>
        <translation>Entspannen Sie Ihren Unterarm… %1</translation>
    </message>
    <message>
        <source>Flex your wrist and hold… %1</source>
        <translation>Beugen Sie das Handgelenk und halten Sie… %1</translation>
    </message>
    <message>
        <source>Calibration failed: %1. Try again.</source>
        <translation>Kalibrierung fehlgeschlagen: %1. Bitte erneut versuchen.</translation>
    </message>
    <message>
        <source>Choose a recording to replay.</source>
        <translation>Wählen Sie eine Aufzeichnung zur Wiedergabe aus.</translation>
    </message>
    <message>
        <source>Cannot replay %1:
%2</source>
        <translation>%1 kann nicht wiedergegeben werden:
%2</translation>
    </message>
    <message>
        <source>Connect the Myo armband first (Scan, then Connect).</source>
        <translation>Verbinden Sie zuerst das Myo-Armband (Suchen, dann Verbinden).</translation>
    </message>
    <message>
        <source>Calibrate the Myo armband first (5 s relaxed, then 5 s flexed).</source>
        <translation>Kalibrieren Sie zuerst das Myo-Armband (5 s entspannt, dann 5 s gebeugt).</translation>
    </message>
    <message>
        <source>EMG: simulated participant</source>
        <translation>EMG: simulierter Teilnehmer</translation>
    </message>
    <message>
        <source>EMG: recording %1</source>
        <translation>EMG: Aufzeichnung %1</translation>
    </message>
    <message>
        <source>EMG: Myo not connected</source>
        <translation>EMG: Myo nicht verbunden</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>überträgt</translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation>verbindet neu</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>verbindet</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>getrennt</translation>
    </message>
    <message>
        <source>EMG: Myo %1, battery %2, %3 Hz, %4 lost, %5</source>
        <translation>EMG: Myo %1, Akku %2, %3 Hz, %4 verloren, %5</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>The EMG source is used in C and C+F only: choose one of them as the condition to use the armband or a recording.</source>
        <translation>Die EMG-Quelle wird nur bei C und C+F verwendet: Wählen Sie eine dieser Bedingungen, um das Armband oder eine Aufzeichnung zu verwenden.</translation>
    </message>
    <message>
        <source>Found %1; Connect now, or wait for the scan to list others.</source>
        <translation>Gefunden: %1; klicken Sie jetzt auf Verbinden oder warten Sie, bis die Suche weitere findet.</translation>
    </message>
    <message>
        <source>%1 The session paused itself; once the armband streams again, resume it (F6). Reconnecting…</source>
        <translation>%1 Die Sitzung wurde automatisch pausiert; sobald das Armband wieder Daten überträgt, setzen Sie sie fort (F6). Verbindung wird wiederhergestellt…</translation>
    </message>
    <message>
        <source>%1 Reconnecting…</source>
        <translation>%1 Verbindung wird wiederhergestellt…</translation>
    </message>
    <message>
        <source>Streaming again.</source>
        <translation>Datenübertragung läuft wieder.</translation>
    </message>
    <message>
        <source>%1 Stop the session (Shift+F5), then connect the armband again.</source>
        <translation>%1 Stoppen Sie die Sitzung (Umschalt+F5) und verbinden Sie dann das Armband erneut.</translation>
    </message>
    <message>
        <source>Calibrated: rest %1, flexion %2 counts, separation d = %3. Ready.</source>
        <translation>Kalibriert: Ruhe %1, Beugung %2 Counts, Trennung d = %3. Bereit.</translation>
    </message>
    <message>
        <source>Calibration refused: flexion does not stand out from rest (separation d = %1, at least %2 needed; rest %3, flexion %4 counts). Check that the armband sits snugly on the upper forearm, then calibrate again: relax completely while it says Relax, then flex the wrist firmly and hold.</source>
        <translation>Kalibrierung abgelehnt: Die Beugung hebt sich nicht von der Ruhe ab (Trennung d = %1, mindestens %2 erforderlich; Ruhe %3, Beugung %4 Counts). Prüfen Sie, ob das Armband fest am oberen Unterarm sitzt, und kalibrieren Sie dann erneut: Entspannen Sie vollständig, solange „Entspannen“ angezeigt wird, beugen Sie dann das Handgelenk kräftig und halten Sie.</translation>
    </message>
    <message>
        <source>Not while a session runs: stop it first.</source>
        <translation>Nicht während einer Sitzung: Stoppen Sie sie zuerst.</translation>
    </message>
    <message>
        <source>Scanning…</source>
        <translation>Suche läuft…</translation>
    </message>
    <message>
        <source>Disconnect the armband first.</source>
        <translation>Trennen Sie zuerst das Armband.</translation>
    </message>
    <message>
        <source>An armband is connected.</source>
        <translation>Ein Armband ist verbunden.</translation>
    </message>
    <message>
        <source>Scan first: Connect needs a listed armband.</source>
        <translation>Suchen Sie zuerst: Verbinden erfordert ein Armband aus der Liste.</translation>
    </message>
    <message>
        <source>Calibrating…</source>
        <translation>Kalibrierung läuft…</translation>
    </message>
    <message>
        <source>Connect the armband first.</source>
        <translation>Verbinden Sie zuerst das Armband.</translation>
    </message>
    <message>
        <source>No armband is connected.</source>
        <translation>Es ist kein Armband verbunden.</translation>
    </message>
    <message>
        <source>Myo armbands found</source>
        <translation>Gefundene Myo-Armbänder</translation>
    </message>
    <message>
        <source>The armbands Scan found: choose the participant&apos;s</source>
        <translation>Die von „Suchen“ gefundenen Armbänder: Wählen Sie das des Teilnehmers</translation>
    </message>
</context>
<context>
    <name>acrl::ui::FeedbackPad</name>
    <message>
        <source>REWARD</source>
        <translation>BELOHNUNG</translation>
    </message>
    <message>
        <source>PUNISH</source>
        <translation>BESTRAFUNG</translation>
    </message>
    <message>
        <source>Reward the robot (+). Shortcut: %1</source>
        <translation>Den Roboter belohnen (+). Tastenkürzel: %1</translation>
    </message>
    <message>
        <source>Punish the robot (−). Shortcut: %1</source>
        <translation>Den Roboter bestrafen (−). Tastenkürzel: %1</translation>
    </message>
</context>
<context>
    <name>acrl::ui::FigureCard</name>
    <message>
        <source>Open large</source>
        <translation>Vergrößert anzeigen</translation>
    </message>
    <message>
        <source>Save as…</source>
        <translation>Speichern unter…</translation>
    </message>
    <message>
        <source>Figure actions</source>
        <translation>Aktionen zur Abbildung</translation>
    </message>
    <message>
        <source>Open the figure large or save it as PNG, PDF or SVG</source>
        <translation>Abbildung vergrößert anzeigen oder als PNG, PDF oder SVG speichern</translation>
    </message>
    <message>
        <source>There is no figure to save.</source>
        <translation>Es gibt keine Abbildung zum Speichern.</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>PNG-Bild (*.png)</translation>
    </message>
    <message>
        <source>PDF document (*.pdf)</source>
        <translation>PDF-Dokument (*.pdf)</translation>
    </message>
    <message>
        <source>SVG drawing (*.svg)</source>
        <translation>SVG-Zeichnung (*.svg)</translation>
    </message>
    <message>
        <source>Save figure</source>
        <translation>Abbildung speichern</translation>
    </message>
    <message>
        <source>Figure not saved</source>
        <translation>Abbildung nicht gespeichert</translation>
    </message>
</context>
<context>
    <name>acrl::ui::LivePlots</name>
    <message>
        <source>angle (rad)</source>
        <translation>Winkel (rad)</translation>
    </message>
    <message>
        <source>EMG (0–1)</source>
        <translation>EMG (0–1)</translation>
    </message>
    <message>
        <source>reward</source>
        <translation>Belohnung</translation>
    </message>
    <message>
        <source>step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>target ± threshold</source>
        <translation>Ziel ± Schwelle</translation>
    </message>
    <message>
        <source>target (right elbow)</source>
        <translation>Ziel (rechter Ellbogen)</translation>
    </message>
    <message>
        <source>learner (left elbow)</source>
        <translation>Lerner (linker Ellbogen)</translation>
    </message>
    <message>
        <source>in use</source>
        <translation>verwendet</translation>
    </message>
    <message>
        <source>ideal</source>
        <translation>ideal</translation>
    </message>
    <message>
        <source>Myo envelope</source>
        <translation>Myo-Hüllkurve</translation>
    </message>
    <message>
        <source>MDP reward</source>
        <translation>MDP-Belohnung</translation>
    </message>
    <message>
        <source>human reward (smeared)</source>
        <translation>menschliche Belohnung (zeitlich verteilt)</translation>
    </message>
    <message>
        <source>+ press</source>
        <translation>Eingabe +</translation>
    </message>
    <message>
        <source>− press</source>
        <translation>Eingabe −</translation>
    </message>
    <message>
        <source>intent μ ± σ</source>
        <translation>Absicht μ ± σ</translation>
    </message>
    <message>
        <source>intent μ</source>
        <translation>Absicht μ</translation>
    </message>
</context>
<context>
    <name>acrl::ui::MainWindow</name>
    <message>
        <source>ACRL Studio</source>
        <translation>ACRL Studio</translation>
    </message>
    <message>
        <source>The condition of the next session</source>
        <translation>Die Bedingung der nächsten Sitzung</translation>
    </message>
    <message>
        <source>Ready: press Start (F5) to run a %1 session.</source>
        <translation>Bereit: Drücken Sie Starten (F5), um eine %1-Sitzung zu beginnen.</translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation>&amp;Starten</translation>
    </message>
    <message>
        <source>Start a new session (F5)</source>
        <translation>Neue Sitzung starten (F5)</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pausieren</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>S&amp;toppen</translation>
    </message>
    <message>
        <source>End the session early (Shift+F5)</source>
        <translation>Sitzung vorzeitig beenden (Umschalt+F5)</translation>
    </message>
    <message>
        <source>&amp;Participant window</source>
        <translation>&amp;Teilnehmerfenster</translation>
    </message>
    <message>
        <source>&amp;Session</source>
        <translation>&amp;Sitzung</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>S&amp;ettings</source>
        <translation>&amp;Einstellungen</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Voreinstellungen…</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About ACRL Studio</source>
        <translation>Ü&amp;ber ACRL Studio</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sitzung</translation>
    </message>
    <message>
        <source>Condition: </source>
        <translation>Bedingung: </translation>
    </message>
    <message>
        <source>Cannot start</source>
        <translation>Start nicht möglich</translation>
    </message>
    <message>
        <source>No EMG source is ready.</source>
        <translation>Es ist keine EMG-Quelle bereit.</translation>
    </message>
    <message>
        <source>Still paused</source>
        <translation>Weiterhin pausiert</translation>
    </message>
    <message>
        <source>The EMG source is not back yet: %1</source>
        <translation>Die EMG-Quelle ist noch nicht wieder verfügbar: %1</translation>
    </message>
    <message>
        <source>Stop the session?</source>
        <translation>Sitzung stoppen?</translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation>&amp;Fortsetzen</translation>
    </message>
    <message>
        <source>Resume the session (F6)</source>
        <translation>Sitzung fortsetzen (F6)</translation>
    </message>
    <message>
        <source>Pause the session (F6)</source>
        <translation>Sitzung pausieren (F6)</translation>
    </message>
    <message>
        <source>Paused.</source>
        <translation>Pausiert.</translation>
    </message>
    <message>
        <source>Session complete: saved.</source>
        <translation>Sitzung abgeschlossen: gespeichert.</translation>
    </message>
    <message>
        <source>Session stopped: saved as aborted.</source>
        <translation>Sitzung gestoppt: als abgebrochen gespeichert.</translation>
    </message>
    <message>
        <source>Session failed: %1</source>
        <translation>Sitzung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>This condition takes no feedback.</source>
        <translation>Diese Bedingung sieht kein Feedback vor.</translation>
    </message>
    <message>
        <source>Condition: %1</source>
        <translation>Bedingung: %1</translation>
    </message>
    <message>
        <source>Step %1/%2</source>
        <translation>Schritt %1/%2</translation>
    </message>
    <message>
        <source>%1 elapsed, %2 left</source>
        <translation>%1 vergangen, %2 verbleibend</translation>
    </message>
    <message>
        <source>MAE %1 rad (last window %2)</source>
        <translation>MAE %1 rad (letztes Fenster %2)</translation>
    </message>
    <message>
        <source>Feedback: %1</source>
        <translation>Feedback: %1</translation>
    </message>
    <message>
        <source>EMG: simulated</source>
        <translation>EMG: simuliert</translation>
    </message>
    <message>
        <source>EMG: none</source>
        <translation>EMG: keine Quelle</translation>
    </message>
    <message>
        <source>Saved: %1 steps</source>
        <translation>Gespeichert: %1 Schritte</translation>
    </message>
    <message>
        <source>NOT SAVING: %1 (retrying; nothing is lost)</source>
        <translation>SPEICHERN FEHLGESCHLAGEN: %1 (neuer Versuch läuft; nichts geht verloren)</translation>
    </message>
    <message>
        <source>The study database refused the run:
%1</source>
        <translation>Die Studiendatenbank hat den Durchgang abgelehnt:
%1</translation>
    </message>
    <message>
        <source>S&amp;tudy</source>
        <translation>S&amp;tudie</translation>
    </message>
    <message>
        <source>&amp;Run a study…</source>
        <translation>Studie &amp;durchführen…</translation>
    </message>
    <message>
        <source>Re&amp;view this database</source>
        <translation>Diese Datenbank aus&amp;werten</translation>
    </message>
    <message>
        <source>Review &amp;another database…</source>
        <translation>&amp;Andere Datenbank auswerten…</translation>
    </message>
    <message>
        <source>&amp;Export to CSV…</source>
        <translation>Als CSV &amp;exportieren…</translation>
    </message>
    <message>
        <source>The run is paused while you decide. Stopping saves it as aborted, with every step taken so far. Stop it?</source>
        <translation>Der Durchgang ist pausiert, während Sie entscheiden. Beim Stoppen wird er als abgebrochen gespeichert, mit allen bisherigen Schritten. Stoppen?</translation>
    </message>
    <message>
        <source>Paused: see the EMG panel.</source>
        <translation>Pausiert: siehe EMG-Bereich.</translation>
    </message>
    <message>
        <source>Ready: set up the EMG source, then press Start (F5) to run a %1 session.</source>
        <translation>Bereit: Richten Sie die EMG-Quelle ein und drücken Sie dann Starten (F5), um eine %1-Sitzung zu beginnen.</translation>
    </message>
    <message>
        <source>Paused: no EMG for %1 s. Resume (F6) once the armband streams again.</source>
        <translation>Pausiert: seit %1 s kein EMG-Signal. Fortsetzen (F6), sobald das Armband wieder Daten überträgt.</translation>
    </message>
    <message>
        <source>Session stopped, the agent diverged: %1. Saved as diverged.</source>
        <translation>Sitzung gestoppt, der Agent ist divergiert: %1. Als divergiert gespeichert.</translation>
    </message>
    <message numerus="yes">
        <source>NOT SAVED: %n step(s) of the last run (%1); kept until you quit, which asks what to do with them</source>
        <translation>
            <numerusform>NICHT GESPEICHERT: %n Schritt des letzten Durchgangs (%1); bleibt bis zum Beenden im Speicher, dann werden Sie gefragt, was damit geschehen soll</numerusform>
            <numerusform>NICHT GESPEICHERT: %n Schritte des letzten Durchgangs (%1); bleiben bis zum Beenden im Speicher, dann werden Sie gefragt, was damit geschehen soll</numerusform>
        </translation>
    </message>
    <message>
        <source>Feedback: %1, budget: %2 left</source>
        <translation>Feedback: %1, Budget: noch %2</translation>
    </message>
    <message>
        <source>Session message</source>
        <translation>Sitzungsmeldung</translation>
    </message>
    <message>
        <source>Note saved at %1 (step %2).</source>
        <translation>Notiz gespeichert bei %1 (Schritt %2).</translation>
    </message>
</context>
<context>
    <name>acrl::ui::NewStudyDialog</name>
    <message>
        <source>New study</source>
        <translation>Neue Studie</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Name:</translation>
    </message>
    <message>
        <source>Study seed:</source>
        <translation>Zufallsstartwert der Studie:</translation>
    </message>
    <message>
        <source>built-in form</source>
        <translation>integriertes Formular</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Consent form</source>
        <translation>Einwilligungsformular</translation>
    </message>
    <message>
        <source>Markdown (*.md);;All files (*)</source>
        <translation>Markdown (*.md);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Consent form:</source>
        <translation>Einwilligungsformular:</translation>
    </message>
    <message>
        <source>%1 (the Nao&apos;s forearm, torque-limited)</source>
        <translation>%1 (der Unterarm des Nao, drehmomentbegrenzt)</translation>
    </message>
    <message>
        <source>%1 (fast, as in batch sweeps)</source>
        <translation>%1 (schnell, wie bei Batch-Sweeps)</translation>
    </message>
    <message>
        <source>Arm:</source>
        <translation>Arm:</translation>
    </message>
    <message>
        <source>Type a name for the study.</source>
        <translation>Geben Sie einen Namen für die Studie ein.</translation>
    </message>
    <message>
        <source>The study seed must be a whole number.</source>
        <translation>Der Zufallsstartwert der Studie muss eine ganze Zahl sein.</translation>
    </message>
    <message>
        <source>The target: a ghost of the left arm where it should be</source>
        <translation>Das Ziel: ein Schattenbild des linken Arms, wo er sein sollte</translation>
    </message>
    <message>
        <source>The threshold band around the target</source>
        <translation>Das Schwellenband um das Ziel</translation>
    </message>
    <message>
        <source>The agent&apos;s intent and uncertainty: an arc over μ ± σ</source>
        <translation>Absicht und Unsicherheit des Agenten: ein Bogen über μ ± σ</translation>
    </message>
    <message>
        <source>The live plots beside the robot</source>
        <translation>Die Live-Diagramme neben dem Roboter</translation>
    </message>
    <message>
        <source>The participant&apos;s window shows</source>
        <translation>Das Fenster der Teilnehmenden zeigt</translation>
    </message>
    <message>
        <source>Parameter %1, recorded with every run</source>
        <translation>Parameter %1, mit jedem Durchgang gespeichert</translation>
    </message>
    <message>
        <source>unlimited</source>
        <translation>unbegrenzt</translation>
    </message>
    <message>
        <source> presses per run</source>
        <translation> Eingaben je Durchgang</translation>
    </message>
    <message>
        <source>Parameter feedbackBudget: presses beyond it are refused and logged; the participant&apos;s window counts the presses left</source>
        <translation>Parameter feedbackBudget: Eingaben darüber hinaus werden abgelehnt und protokolliert; das Fenster der Teilnehmenden zählt die verbleibenden</translation>
    </message>
    <message>
        <source>Feedback budget:</source>
        <translation>Feedback-Budget:</translation>
    </message>
    <message>
        <source>Task</source>
        <translation>Aufgabe</translation>
    </message>
    <message>
        <source>proportional to the error (the paper&apos;s)</source>
        <translation>proportional zum Fehler (wie im Artikel)</translation>
    </message>
    <message>
        <source>constant</source>
        <translation>konstant</translation>
    </message>
    <message>
        <source>Parameter punishment: what the reward gives outside the band, recorded with every run</source>
        <translation>Parameter punishment: was die Belohnung außerhalb des Bands gibt, mit jedem Durchgang gespeichert</translation>
    </message>
    <message>
        <source>Punishment outside the band</source>
        <translation>Bestrafung außerhalb des Bands</translation>
    </message>
    <message>
        <source>Punishment outside the band:</source>
        <translation>Bestrafung außerhalb des Bands:</translation>
    </message>
    <message>
        <source>Parameter constantPunishment: with a constant punishment, the reward outside the band is minus this</source>
        <translation>Parameter constantPunishment: bei konstanter Bestrafung ist die Belohnung außerhalb des Bands minus dieser Wert</translation>
    </message>
    <message>
        <source>Constant punishment</source>
        <translation>Konstante Bestrafung</translation>
    </message>
    <message>
        <source>Constant punishment:</source>
        <translation>Konstante Bestrafung:</translation>
    </message>
    <message>
        <source>two set points (the paper&apos;s)</source>
        <translation>zwei Sollwerte (wie im Artikel)</translation>
    </message>
    <message>
        <source>several set points in turn</source>
        <translation>mehrere Sollwerte nacheinander</translation>
    </message>
    <message>
        <source>fluid, no set points</source>
        <translation>fließend, ohne Sollwerte</translation>
    </message>
    <message>
        <source>Parameter trajectory: how the right arm moves, recorded with every run</source>
        <translation>Parameter trajectory: wie sich der rechte Arm bewegt, mit jedem Durchgang gespeichert</translation>
    </message>
    <message>
        <source>Target motion</source>
        <translation>Bewegung des Ziels</translation>
    </message>
    <message>
        <source>Target motion:</source>
        <translation>Bewegung des Ziels:</translation>
    </message>
    <message>
        <source>Parameter setPoints: the angles visited in turn, one per half window, in radians, separated by commas (0.35,0.8,1.22)</source>
        <translation>Parameter setPoints: die nacheinander angefahrenen Winkel, einer je halbes Fenster, in Radiant, durch Kommas getrennt (0.35,0.8,1.22)</translation>
    </message>
    <message>
        <source>Set points in radians</source>
        <translation>Sollwerte in Radiant</translation>
    </message>
    <message>
        <source>Set points (rad):</source>
        <translation>Sollwerte (rad):</translation>
    </message>
    <message>
        <source>The parameters are refused: %1</source>
        <translation>Die Parameter werden abgelehnt: %1</translation>
    </message>
    <message>
        <source>The study&apos;s name in the runner and the review</source>
        <translation>Der Name der Studie bei Durchführung und Auswertung</translation>
    </message>
    <message>
        <source>The seed of the participants&apos; condition orders and runs</source>
        <translation>Der Startwert der Bedingungsreihenfolgen und Durchgänge der Teilnehmer</translation>
    </message>
    <message>
        <source>A Markdown file; empty for the built-in form</source>
        <translation>Eine Markdown-Datei; leer für das eingebaute Formular</translation>
    </message>
    <message>
        <source>The simulated arm the participants train</source>
        <translation>Der simulierte Arm, den die Teilnehmer trainieren</translation>
    </message>
</context>
<context>
    <name>acrl::ui::NoteBar</name>
    <message>
        <source>&amp;Note:</source>
        <translation>&amp;Notiz:</translation>
    </message>
    <message>
        <source>Write a &amp;note</source>
        <translation>&amp;Notiz schreiben</translation>
    </message>
    <message>
        <source>Note for the run&apos;s log, Enter to save</source>
        <translation>Notiz für das Protokoll des Durchgangs, Eingabe zum Speichern</translation>
    </message>
    <message>
        <source>A note on the run, stored with its step and time (%1). No names: it is study data. Enter saves it, Esc goes back to the session and keeps the text.</source>
        <translation>Eine Notiz zum Durchgang, gespeichert mit Schritt und Uhrzeit (%1). Keine Namen: Sie gehört zu den Studiendaten. Eingabe speichert sie, Esc kehrt zur Sitzung zurück und behält den Text.</translation>
    </message>
    <message>
        <source>Note on the run</source>
        <translation>Notiz zum Durchgang</translation>
    </message>
    <message>
        <source>Stored with the run&apos;s step and time when you press Enter; Esc returns to the session</source>
        <translation>Wird beim Drücken der Eingabetaste mit Schritt und Uhrzeit des Durchgangs gespeichert; Esc kehrt zur Sitzung zurück</translation>
    </message>
</context>
<context>
    <name>acrl::ui::PartPage</name>
    <message>
        <source>6. Parts</source>
        <translation>6. Teile</translation>
    </message>
    <message>
        <source>Show instructions</source>
        <translation>Anweisungen anzeigen</translation>
    </message>
    <message>
        <source>Start part</source>
        <translation>Teil starten</translation>
    </message>
    <message>
        <source>complete</source>
        <translation>abgeschlossen</translation>
    </message>
    <message>
        <source>to do</source>
        <translation>ausstehend</translation>
    </message>
    <message>
        <source>running</source>
        <translation>läuft</translation>
    </message>
    <message>
        <source>next</source>
        <translation>als Nächstes</translation>
    </message>
    <message>
        <source>Part %1: %2 (%3)</source>
        <translation>Teil %1: %2 (%3)</translation>
    </message>
    <message>
        <source>Show the instructions of part %1 on the participant&apos;s window, then start it.</source>
        <translation>Zeigen Sie die Anweisungen für Teil %1 im Teilnehmerfenster an und starten Sie ihn dann.</translation>
    </message>
    <message>
        <source>Part %1 ended early; its run is saved as aborted. Its instructions are back on the participant&apos;s window: start it again when they are ready.</source>
        <translation>Teil %1 wurde vorzeitig beendet; sein Durchgang ist als abgebrochen gespeichert. Seine Anweisungen werden wieder im Teilnehmerfenster angezeigt: Starten Sie ihn erneut, sobald der Teilnehmer bereit ist.</translation>
    </message>
    <message>
        <source>The instructions are on the participant&apos;s window. Start part %1 when they are ready.</source>
        <translation>Die Anweisungen werden im Teilnehmerfenster angezeigt. Starten Sie Teil %1, sobald der Teilnehmer bereit ist.</translation>
    </message>
    <message>
        <source>Part %1 done: the participant&apos;s window shows a break. Show the instructions of part %2 when they are ready.</source>
        <translation>Teil %1 abgeschlossen: Das Teilnehmerfenster zeigt eine Pause an. Zeigen Sie die Anweisungen für Teil %2 an, sobald der Teilnehmer bereit ist.</translation>
    </message>
    <message>
        <source>Start part %1</source>
        <translation>Teil %1 starten</translation>
    </message>
    <message>
        <source>Part %1 of %2: %3, %4</source>
        <translation>Teil %1 von %2: %3, %4</translation>
    </message>
    <message>
        <source>Arm: %1 (the study&apos;s parameters).</source>
        <translation>Arm: %1 (Parameter der Studie).</translation>
    </message>
    <message>
        <source>Part %1 running: %2 left of %3.</source>
        <translation>Teil %1 läuft: noch %2 von %3.</translation>
    </message>
</context>
<context>
    <name>acrl::ui::ParticipantPage</name>
    <message>
        <source>2. Participant</source>
        <translation>2. Teilnehmer</translation>
    </message>
    <message>
        <source>Enrol a new participant, or choose one to resume at their next unfinished part. Participants are known by a generated code only.</source>
        <translation>Nehmen Sie einen neuen Teilnehmer auf oder wählen Sie einen aus, um mit seinem nächsten offenen Teil fortzufahren. Teilnehmer werden ausschließlich unter einem generierten Code geführt.</translation>
    </message>
    <message>
        <source>Enrol new participant…</source>
        <translation>Neuen Teilnehmer aufnehmen…</translation>
    </message>
    <message>
        <source>Withdraw…</source>
        <translation>Rücktritt…</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>Weiter</translation>
    </message>
    <message>
        <source>%1   order %2   %3%4</source>
        <translation>%1   Reihenfolge %2   %3%4</translation>
    </message>
    <message>
        <source>, next: part %1</source>
        <translation>, als Nächstes: Teil %1</translation>
    </message>
    <message>
        <source>No participant selected.</source>
        <translation>Kein Teilnehmer ausgewählt.</translation>
    </message>
    <message>
        <source>Selected: %1, withdrawn.</source>
        <translation>Ausgewählt: %1, zurückgetreten.</translation>
    </message>
    <message>
        <source>Selected: %1, order %2: every part done.</source>
        <translation>Ausgewählt: %1, Reihenfolge %2: alle Teile abgeschlossen.</translation>
    </message>
    <message>
        <source>Selected: %1, order %2, next: part %3.</source>
        <translation>Ausgewählt: %1, Reihenfolge %2, als Nächstes: Teil %3.</translation>
    </message>
    <message>
        <source>Participants</source>
        <translation>Teilnehmer</translation>
    </message>
    <message>
        <source>The study&apos;s participants by code: choose one to go on</source>
        <translation>Die Teilnehmer der Studie nach Code: Wählen Sie einen, um fortzufahren</translation>
    </message>
</context>
<context>
    <name>acrl::ui::ParticipantWindow</name>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>%1 presses left</source>
        <translation>noch %1 Eingaben</translation>
    </message>
    <message>
        <source>1 press left</source>
        <translation>noch 1 Eingabe</translation>
    </message>
    <message>
        <source>No presses left: the feedback budget is spent.</source>
        <translation>Keine Eingaben mehr: Das Feedback-Budget ist aufgebraucht.</translation>
    </message>
</context>
<context>
    <name>acrl::ui::PracticePage</name>
    <message>
        <source>5. Practice (optional)</source>
        <translation>5. Übung (optional)</translation>
    </message>
    <message>
        <source>Run practice</source>
        <translation>Übung starten</translation>
    </message>
    <message>
        <source>Run practice again</source>
        <translation>Übung wiederholen</translation>
    </message>
    <message>
        <source>Continue</source>
        <translation>Weiter</translation>
    </message>
    <message>
        <source>Skip practice</source>
        <translation>Übung überspringen</translation>
    </message>
    <message>
        <source>A C+F session of %1 (%2 steps) to get used to the armband and the buttons. It is stored as a practice run and left out of the analyses.</source>
        <translation>Eine C+F-Sitzung von %1 (%2 Schritte), um sich an das Armband und die Tasten zu gewöhnen. Sie wird als Übungsdurchgang gespeichert und nicht in die Analysen einbezogen.</translation>
    </message>
    <message>
        <source>The practice instructions are on the participant&apos;s window.</source>
        <translation>Die Anweisungen für die Übung werden im Teilnehmerfenster angezeigt.</translation>
    </message>
    <message>
        <source>Practice %1 done. Run it again, or continue.</source>
        <translation>Übung %1 abgeschlossen. Wiederholen Sie sie oder fahren Sie fort.</translation>
    </message>
    <message>
        <source>Practice %1 ended early. Run it again, or continue.</source>
        <translation>Übung %1 vorzeitig beendet. Wiederholen Sie sie oder fahren Sie fort.</translation>
    </message>
    <message>
        <source>Practice %1 running: %2 left.</source>
        <translation>Übung %1 läuft: noch %2.</translation>
    </message>
</context>
<context>
    <name>acrl::ui::PreferencesDialog</name>
    <message>
        <source>the default: %1</source>
        <translation>Standard: %1</translation>
    </message>
    <message>
        <source>Preferences</source>
        <translation>Voreinstellungen</translation>
    </message>
    <message>
        <source>REWARD key:</source>
        <translation>Taste BELOHNUNG:</translation>
    </message>
    <message>
        <source>PUNISH key:</source>
        <translation>Taste BESTRAFUNG:</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Study database</source>
        <translation>Studiendatenbank</translation>
    </message>
    <message>
        <source>Study databases (*.sqlite *.db)</source>
        <translation>Studiendatenbanken (*.sqlite *.db)</translation>
    </message>
    <message>
        <source>Study database at start:</source>
        <translation>Studiendatenbank beim Start:</translation>
    </message>
    <message>
        <source>In use now: %1. A change applies from the next start; an empty field opens the default.</source>
        <translation>Derzeit verwendet: %1. Eine Änderung gilt ab dem nächsten Start; ein leeres Feld öffnet die Standarddatenbank.</translation>
    </message>
    <message>
        <source>The file the next start opens; empty for the default</source>
        <translation>Die Datei, die der nächste Start öffnet; leer für die Standarddatei</translation>
    </message>
    <message>
        <source>The system&apos;s</source>
        <translation>Die des Systems</translation>
    </message>
    <message>
        <source>Language:</source>
        <translation>Sprache:</translation>
    </message>
    <message>
        <source>A change applies from the next start; --language overrides it for one start.</source>
        <translation>Eine Änderung gilt ab dem nächsten Start; --language ersetzt sie für einen Start.</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
    <message>
        <source>The language of the windows from the next start; the system&apos;s by default</source>
        <translation>Die Sprache der Fenster ab dem nächsten Start; standardmäßig die des Systems</translation>
    </message>
</context>
<context>
    <name>acrl::ui::ReplayPane</name>
    <message>
        <source>Play</source>
        <translation>Abspielen</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Run %1 has no logged steps (%2).</source>
        <translation>Durchgang %1 enthält keine aufgezeichneten Schritte (%2).</translation>
    </message>
    <message>
        <source>  &lt;b style=&apos;color:#b71c1c&apos;&gt;%1: %2&lt;/b&gt;</source>
        <translation>  &lt;b style=&apos;color:#b71c1c&apos;&gt;%1: %2&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Run %1, %2, %3 steps on the %8 arm. MAE over the last %9 steps %4 rad; EMG error %5; feedback %6; converged at %7.</source>
        <translation>Durchgang %1, %2, %3 Schritte (Arm: %8). MAE über die letzten %9 Schritte: %4 rad; EMG-Fehler %5; Feedback %6; Konvergenz: %7.</translation>
    </message>
    <message>
        <source>never</source>
        <translation>nie</translation>
    </message>
    <message>
        <source>step %1</source>
        <translation>Schritt %1</translation>
    </message>
    <message>
        <source>unrecorded</source>
        <translation>nicht erfasst</translation>
    </message>
    <message>
        <source>step %1 / %2, %3 s</source>
        <translation>Schritt %1 / %2, %3 s</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>target</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <source>band</source>
        <translation>Band</translation>
    </message>
    <message>
        <source>the agent&apos;s intent</source>
        <translation>die Absicht des Agenten</translation>
    </message>
    <message>
        <source>plots</source>
        <translation>Diagramme</translation>
    </message>
    <message>
        <source>Participant saw: the arms only.</source>
        <translation>Die Teilnehmenden sahen: nur die Arme.</translation>
    </message>
    <message>
        <source>Participant saw: the arms, %1.</source>
        <translation>Die Teilnehmenden sahen: die Arme, %1.</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Notiz</translation>
    </message>
    <message>
        <source>The run&apos;s notes; click one to go to its step</source>
        <translation>Die Notizen des Durchgangs; ein Klick springt zu ihrem Schritt</translation>
    </message>
    <message>
        <source>Replay speed</source>
        <translation>Wiedergabegeschwindigkeit</translation>
    </message>
    <message>
        <source>How many times faster than the run the replay plays</source>
        <translation>Wie viel schneller als der Durchgang die Wiedergabe abläuft</translation>
    </message>
    <message>
        <source>Replay position</source>
        <translation>Wiedergabeposition</translation>
    </message>
    <message>
        <source>The step the replay shows; the arrow keys step</source>
        <translation>Der angezeigte Schritt; die Pfeiltasten gehen schrittweise</translation>
    </message>
    <message>
        <source>Step %1: %2</source>
        <translation>Schritt %1: %2</translation>
    </message>
</context>
<context>
    <name>acrl::ui::ReviewWindow</name>
    <message>
        <source>Review</source>
        <translation>Auswertung</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Open database…</source>
        <translation>Datenbank ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Study database</source>
        <translation>Studiendatenbank</translation>
    </message>
    <message>
        <source>Study databases (*.sqlite *.db);;All files (*)</source>
        <translation>Studiendatenbanken (*.sqlite *.db);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>&amp;Schließen</translation>
    </message>
    <message>
        <source>Runs and replay</source>
        <translation>Durchgänge und Wiedergabe</translation>
    </message>
    <message>
        <source>%1 does not exist.</source>
        <translation>%1 existiert nicht.</translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation>%1 kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <source>%1

The file may be damaged or not a study database.</source>
        <translation>%1

Die Datei ist möglicherweise beschädigt oder keine Studiendatenbank.</translation>
    </message>
    <message>
        <source>Review: %1</source>
        <translation>Auswertung: %1</translation>
    </message>
    <message>
        <source>Studies: %1</source>
        <translation>Studien: %1</translation>
    </message>
    <message>
        <source>Parts of %1 cannot be read; the rest is shown.

%2</source>
        <translation>Teile von %1 können nicht gelesen werden; der Rest wird angezeigt.

%2</translation>
    </message>
    <message>
        <source>Run %1: %2</source>
        <translation>Durchgang %1: %2</translation>
    </message>
    <message numerus="yes">
        <source>%n run(s).</source>
        <translation>
            <numerusform>%n Durchgang.</numerusform>
            <numerusform>%n Durchgänge.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n problem(s) while reading.</source>
        <translation>
            <numerusform>%n Problem beim Lesen.</numerusform>
            <numerusform>%n Probleme beim Lesen.</numerusform>
        </translation>
    </message>
    <message>
        <source>Run %1 cannot be read: %2</source>
        <translation>Durchgang %1 kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <source>Analyses</source>
        <translation>Auswertungen</translation>
    </message>
    <message numerus="yes">
        <source>Computing the metrics of %n run(s)…</source>
        <translation>
            <numerusform>Die Kennwerte von %n Durchgang werden berechnet…</numerusform>
            <numerusform>Die Kennwerte von %n Durchgängen werden berechnet…</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>acrl::ui::RunBrowser</name>
    <message>
        <source>Run</source>
        <translation>Durchgang</translation>
    </message>
    <message>
        <source>Condition</source>
        <translation>Bedingung</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Steps</source>
        <translation>Schritte</translation>
    </message>
    <message>
        <source>MAE (rad)</source>
        <translation>MAE (rad)</translation>
    </message>
    <message>
        <source>EMG error</source>
        <translation>EMG-Fehler</translation>
    </message>
    <message>
        <source>Feedback</source>
        <translation>Feedback</translation>
    </message>
    <message>
        <source>Converged at</source>
        <translation>Konvergiert bei Schritt</translation>
    </message>
    <message>
        <source>Arm</source>
        <translation>Arm</translation>
    </message>
    <message>
        <source>The arm the run really ran: simbody (the simulated Nao) or kinematic (the ideal servo)</source>
        <translation>Der Arm, mit dem der Durchgang tatsächlich lief: simbody (der simulierte Nao) oder kinematic (der ideale Servo)</translation>
    </message>
    <message>
        <source>planned</source>
        <translation>geplant</translation>
    </message>
    <message>
        <source>running</source>
        <translation>läuft</translation>
    </message>
    <message>
        <source>complete</source>
        <translation>abgeschlossen</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>unterbrochen</translation>
    </message>
    <message>
        <source>diverged</source>
        <translation>divergiert</translation>
    </message>
    <message>
        <source>the application ended during the run</source>
        <translation>die Anwendung wurde während des Durchgangs beendet</translation>
    </message>
    <message>
        <source>stopped by the experimenter at step %1</source>
        <translation>von der Versuchsleitung bei Schritt %1 gestoppt</translation>
    </message>
    <message>
        <source>Participant %1</source>
        <translation>Teilnehmer %1</translation>
    </message>
    <message>
        <source>Simulated runs</source>
        <translation>Simulierte Durchgänge</translation>
    </message>
    <message>
        <source>Sessions outside a study</source>
        <translation>Sitzungen außerhalb einer Studie</translation>
    </message>
    <message>
        <source>#%1 (part %2)</source>
        <translation>#%1 (Teil %2)</translation>
    </message>
    <message>
        <source>#%1</source>
        <translation>#%1</translation>
    </message>
    <message>
        <source> (practice)</source>
        <translation> (Übung)</translation>
    </message>
    <message>
        <source>This run did not finish; what was logged is shown.</source>
        <translation>Dieser Durchgang wurde nicht abgeschlossen; angezeigt wird, was aufgezeichnet wurde.</translation>
    </message>
    <message>
        <source>computing…</source>
        <translation>wird berechnet…</translation>
    </message>
    <message>
        <source>unreadable</source>
        <translation>unlesbar</translation>
    </message>
    <message>
        <source>never</source>
        <translation>nie</translation>
    </message>
    <message>
        <source>counting…</source>
        <translation>wird gezählt…</translation>
    </message>
    <message>
        <source>diverged at step %1 (%2 is not finite)</source>
        <translation>bei Schritt %1 divergiert (%2 ist nicht endlich)</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>Durchgänge</translation>
    </message>
    <message>
        <source>The database&apos;s runs by study and participant: choose one to replay it</source>
        <translation>Die Durchgänge der Datenbank nach Studie und Teilnehmer: Wählen Sie einen zur Wiedergabe</translation>
    </message>
</context>
<context>
    <name>acrl::ui::RunnerPage</name>
    <message>
        <source>‹ Back</source>
        <translation>‹ Zurück</translation>
    </message>
    <message>
        <source>Not at this step.</source>
        <translation>In diesem Schritt nicht möglich.</translation>
    </message>
    <message>
        <source>This is the first step.</source>
        <translation>Dies ist der erste Schritt.</translation>
    </message>
    <message>
        <source>Choose a study first, or create one.</source>
        <translation>Wählen Sie zuerst eine Studie aus oder legen Sie eine an.</translation>
    </message>
    <message>
        <source>Enrol a participant, or choose one from the list, first.</source>
        <translation>Nehmen Sie zuerst einen Teilnehmer auf oder wählen Sie einen aus der Liste.</translation>
    </message>
    <message>
        <source>This participant has withdrawn.</source>
        <translation>Dieser Teilnehmer ist zurückgetreten.</translation>
    </message>
    <message>
        <source>No valid consent for this study&apos;s form: show the consent form first.</source>
        <translation>Keine gültige Einwilligung für das Formular dieser Studie: Zeigen Sie zuerst das Einwilligungsformular an.</translation>
    </message>
    <message>
        <source>The EMG source is not ready: connect and calibrate the Myo in the main window&apos;s EMG source panel.</source>
        <translation>Die EMG-Quelle ist nicht bereit: Verbinden und kalibrieren Sie das Myo im Bereich „EMG-Quelle“ des Hauptfensters.</translation>
    </message>
    <message>
        <source>A run is live: wait for it to end, or stop it in the main window.</source>
        <translation>Ein Durchgang läuft: Warten Sie, bis er endet, oder stoppen Sie ihn im Hauptfenster.</translation>
    </message>
    <message>
        <source>No run is live.</source>
        <translation>Es läuft kein Durchgang.</translation>
    </message>
    <message>
        <source>Show this part&apos;s instructions to the participant first.</source>
        <translation>Zeigen Sie dem Teilnehmer zuerst die Anweisungen für diesen Teil.</translation>
    </message>
    <message>
        <source>The part before is recorded: it cannot be run again from here.</source>
        <translation>Der vorherige Teil ist gespeichert: Er kann von hier aus nicht erneut durchgeführt werden.</translation>
    </message>
    <message>
        <source>This participant&apos;s session is complete.</source>
        <translation>Die Sitzung dieses Teilnehmers ist abgeschlossen.</translation>
    </message>
</context>
<context>
    <name>acrl::ui::SessionController</name>
    <message>
        <source>No condition chosen.</source>
        <translation>Keine Bedingung ausgewählt.</translation>
    </message>
    <message numerus="yes">
        <source>The previous run&apos;s last %n step(s) are not saved yet: the study database cannot be written (%1). Free some space, or quit to save them elsewhere.</source>
        <translation>
            <numerusform>%n Schritt am Ende des vorherigen Durchgangs ist noch nicht gespeichert: In die Studiendatenbank kann nicht geschrieben werden (%1). Geben Sie Speicherplatz frei oder beenden Sie die Anwendung, um ihn an anderer Stelle zu speichern.</numerusform>
            <numerusform>%n Schritte am Ende des vorherigen Durchgangs sind noch nicht gespeichert: In die Studiendatenbank kann nicht geschrieben werden (%1). Geben Sie Speicherplatz frei oder beenden Sie die Anwendung, um sie an anderer Stelle zu speichern.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>acrl::ui::SimulatedRuns</name>
    <message>
        <source>Running sim(C+F) and sim(C)…</source>
        <translation>sim(C+F) und sim(C) werden ausgeführt…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message numerus="yes">
        <source>Piloting %n simulated participant(s) of %1…</source>
        <translation>
            <numerusform>Pilot mit %n simulierten Teilnehmenden aus %1…</numerusform>
            <numerusform>Pilot mit %n simulierten Teilnehmenden aus %1…</numerusform>
        </translation>
    </message>
    <message>
        <source>Population file…</source>
        <translation>Populationsdatei…</translation>
    </message>
    <message>
        <source>Simulated participants</source>
        <translation>Simulierte Teilnehmende</translation>
    </message>
    <message>
        <source>Population the participants are drawn from:</source>
        <translation>Population, aus der die Teilnehmenden gezogen werden:</translation>
    </message>
    <message>
        <source>Population file</source>
        <translation>Populationsdatei</translation>
    </message>
    <message>
        <source>Population files (*.json)</source>
        <translation>Populationsdateien (*.json)</translation>
    </message>
</context>
<context>
    <name>acrl::ui::StudioApplication</name>
    <message>
        <source>ACRL Studio</source>
        <translation>ACRL Studio</translation>
    </message>
    <message>
        <source>The parameters cannot be used:
%1</source>
        <translation>Die Parameter können nicht verwendet werden:
%1</translation>
    </message>
    <message>
        <source>Cannot use the parameters (%1):
%2</source>
        <translation>Die Parameter (%1) können nicht verwendet werden:
%2</translation>
    </message>
    <message>
        <source>defaults</source>
        <translation>Standardwerte</translation>
    </message>
    <message>
        <source>Cannot open the study database %1:
%2</source>
        <translation>Die Studiendatenbank %1 kann nicht geöffnet werden:
%2</translation>
    </message>
    <message>
        <source>Cannot open the consent records %1:
%2</source>
        <translation>Die Einwilligungsdatei %1 kann nicht geöffnet werden:
%2</translation>
    </message>
    <message>
        <source>Interrupted runs</source>
        <translation>Unterbrochene Durchgänge</translation>
    </message>
    <message numerus="yes">
        <source>%n run(s) ended without being closed (the application stopped during them). They are marked interrupted; their steps up to the last second are kept.</source>
        <translation>
            <numerusform>%n Durchgang wurde nicht ordnungsgemäß abgeschlossen (die Anwendung wurde währenddessen beendet). Er ist als unterbrochen markiert; seine Schritte bis zur letzten Sekunde bleiben erhalten.</numerusform>
            <numerusform>%n Durchgänge wurden nicht ordnungsgemäß abgeschlossen (die Anwendung wurde währenddessen beendet). Sie sind als unterbrochen markiert; ihre Schritte bis zur letzten Sekunde bleiben erhalten.</numerusform>
        </translation>
    </message>
    <message>
        <source>Export the study database to</source>
        <translation>Studiendatenbank exportieren nach</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Export</translation>
    </message>
    <message>
        <source>%1 already holds files. Replace the export files in it?</source>
        <translation>%1 enthält bereits Dateien. Die Exportdateien darin ersetzen?</translation>
    </message>
    <message>
        <source>Exported %1 runs and %2 steps to %3.</source>
        <translation>%1 Durchgänge und %2 Schritte nach %3 exportiert.</translation>
    </message>
    <message>
        <source>Stop the run</source>
        <translation>Durchgang stoppen</translation>
    </message>
    <message>
        <source>Keep running</source>
        <translation>Weiterlaufen lassen</translation>
    </message>
    <message>
        <source>

Participant %1 can resume later at part %2 of 3.</source>
        <translation>

Teilnehmer %1 kann später mit Teil %2 von 3 fortfahren.</translation>
    </message>
    <message>
        <source>Quit during a run?</source>
        <translation>Während eines Durchgangs beenden?</translation>
    </message>
    <message>
        <source>A run is live; it is paused while you decide. Quitting stops it and saves it as aborted, with every step taken so far.</source>
        <translation>Ein Durchgang läuft; er ist pausiert, während Sie entscheiden. Beim Beenden wird er gestoppt und als abgebrochen gespeichert, mit allen bisherigen Schritten.</translation>
    </message>
    <message>
        <source>Quit during a participant&apos;s session?</source>
        <translation>Während der Sitzung eines Teilnehmers beenden?</translation>
    </message>
    <message>
        <source>Quit ACRL Studio now?</source>
        <translation>ACRL Studio jetzt beenden?</translation>
    </message>
    <message>
        <source>Close the study runner during a part?</source>
        <translation>Studienablauf während eines Teils schließen?</translation>
    </message>
    <message>
        <source>A part is live; it is paused while you decide. Closing the study runner stops it and saves it as aborted, with every step taken so far.</source>
        <translation>Ein Teil läuft; er ist pausiert, während Sie entscheiden. Beim Schließen des Studienablaufs wird er gestoppt und als abgebrochen gespeichert, mit allen bisherigen Schritten.</translation>
    </message>
    <message>
        <source>The study database cannot be opened for sessions here:
%1</source>
        <translation>Die Studiendatenbank kann hier nicht für Sitzungen geöffnet werden:
%1</translation>
    </message>
    <message>
        <source>Open for review</source>
        <translation>Zur Auswertung öffnen</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Beenden</translation>
    </message>
    <message>
        <source>Consent records</source>
        <translation>Einwilligungsdatei</translation>
    </message>
    <message>
        <source>--autostart: the session did not start</source>
        <translation>--autostart: Die Sitzung konnte nicht gestartet werden</translation>
    </message>
    <message>
        <source>%1 of its %2 steps, %3 presses, %4 raw EMG samples and %5 notes</source>
        <translation>%1 seiner %2 Schritte, %3 Eingaben, %4 Roh-EMG-Abtastwerte und %5 Notizen</translation>
    </message>
    <message>
        <source>Steps not saved</source>
        <translation>Schritte nicht gespeichert</translation>
    </message>
    <message>
        <source>Run %1 has ended, but the study database could not take %2:
%3

They are only in memory. Retry once the disk has room, save the whole run to another file, or discard them knowingly.</source>
        <translation>Durchgang %1 ist beendet, aber die Studiendatenbank konnte %2 nicht aufnehmen:
%3

Diese Daten befinden sich nur im Arbeitsspeicher. Versuchen Sie es erneut, sobald auf dem Datenträger wieder Platz ist, speichern Sie den gesamten Durchgang in einer anderen Datei, oder verwerfen Sie sie bewusst.</translation>
    </message>
    <message>
        <source>Retry</source>
        <translation>Erneut versuchen</translation>
    </message>
    <message>
        <source>Save to another file…</source>
        <translation>In anderer Datei speichern…</translation>
    </message>
    <message>
        <source>Discard them</source>
        <translation>Verwerfen</translation>
    </message>
    <message>
        <source>Don&apos;t quit</source>
        <translation>Nicht beenden</translation>
    </message>
    <message>
        <source>Save the whole run to a new study database</source>
        <translation>Gesamten Durchgang in einer neuen Studiendatenbank speichern</translation>
    </message>
    <message>
        <source>Study databases (*.sqlite)</source>
        <translation>Studiendatenbanken (*.sqlite)</translation>
    </message>
    <message>
        <source>The whole run (%1 steps) is saved as run %2 of %3.</source>
        <translation>Der gesamte Durchgang (%1 Schritte) ist als Durchgang %2 in %3 gespeichert.</translation>
    </message>
    <message>
        <source>Run saved to another file</source>
        <translation>Durchgang in anderer Datei gespeichert</translation>
    </message>
    <message>
        <source>The study database marks run %1 aborted, saying where it went.</source>
        <translation>Die Studiendatenbank markiert Durchgang %1 als abgebrochen und vermerkt, wo er gespeichert wurde.</translation>
    </message>
    <message>
        <source>The study database could not take even the run&apos;s status: it will show run %1 as interrupted when it is next opened.</source>
        <translation>Die Studiendatenbank konnte nicht einmal den Status des Durchgangs aufnehmen: Beim nächsten Öffnen zeigt sie Durchgang %1 als unterbrochen an.</translation>
    </message>
    <message>
        <source>Run not saved</source>
        <translation>Durchgang nicht gespeichert</translation>
    </message>
    <message>
        <source>Cannot save the run to %1:
%2
Nothing was dropped.</source>
        <translation>Der Durchgang kann nicht in %1 gespeichert werden:
%2
Es wurde nichts verworfen.</translation>
    </message>
    <message>
        <source>run %1: %2 were not saved and were discarded</source>
        <translation>Durchgang %1: %2 wurden nicht gespeichert und verworfen</translation>
    </message>
    <message>
        <source>Steps discarded</source>
        <translation>Schritte verworfen</translation>
    </message>
    <message>
        <source>Discarded %1 of run %2.</source>
        <translation>Aus Durchgang %2 verworfen: %1.</translation>
    </message>
    <message>
        <source>The study database marks the run aborted, naming what was lost.</source>
        <translation>Die Studiendatenbank markiert den Durchgang als abgebrochen und vermerkt, was verloren ging.</translation>
    </message>
    <message>
        <source>run %1: %2 were not saved (%3) and are lost; %4</source>
        <translation>Durchgang %1: %2 wurden nicht gespeichert (%3) und sind verloren; %4</translation>
    </message>
    <message>
        <source>the run is marked aborted, naming what was lost</source>
        <translation>der Durchgang ist als abgebrochen markiert, mit einem Vermerk, was verloren ging</translation>
    </message>
    <message>
        <source>its status could not be written either, so the next start marks it interrupted</source>
        <translation>auch sein Status konnte nicht geschrieben werden, daher markiert ihn der nächste Start als unterbrochen</translation>
    </message>
</context>
<context>
    <name>acrl::ui::StudyPage</name>
    <message>
        <source>1. Study</source>
        <translation>1. Studie</translation>
    </message>
    <message>
        <source>Choose the study, or create one. Its parameters are those of the main window, and are locked once the first participant starts.</source>
        <translation>Wählen Sie die Studie aus oder legen Sie eine neue an. Sie übernimmt die Parameter des Hauptfensters; diese werden gesperrt, sobald der erste Teilnehmer beginnt.</translation>
    </message>
    <message>
        <source>New study…</source>
        <translation>Neue Studie…</translation>
    </message>
    <message>
        <source>Run simulated conditions…</source>
        <translation>Simulierte Bedingungen ausführen…</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>Weiter</translation>
    </message>
    <message>
        <source>%1 (seed %2, parameters v%3)</source>
        <translation>%1 (Seed %2, Parameter v%3)</translation>
    </message>
    <message>
        <source>Each part: %1 steps of %2 ms (%3). Arm: %4.</source>
        <translation>Jeder Teil: %1 Schritte zu je %2 ms (%3). Arm: %4.</translation>
    </message>
    <message>
        <source>No study yet: create one.</source>
        <translation>Noch keine Studie: Legen Sie eine an.</translation>
    </message>
    <message>
        <source>Study</source>
        <translation>Studie</translation>
    </message>
    <message>
        <source>The study whose participants the runner enrols</source>
        <translation>Die Studie, deren Teilnehmer die Durchführung aufnimmt</translation>
    </message>
</context>
<context>
    <name>acrl::ui::StudyRunner</name>
    <message>
        <source>Study runner</source>
        <translation>Studienablauf</translation>
    </message>
    <message>
        <source>New study</source>
        <translation>Neue Studie</translation>
    </message>
    <message>
        <source>Consent form</source>
        <translation>Einwilligungsformular</translation>
    </message>
    <message>
        <source>Simulated conditions</source>
        <translation>Simulierte Bedingungen</translation>
    </message>
    <message>
        <source>Runs of sim(C+F) and of sim(C):</source>
        <translation>Anzahl der Durchgänge von sim(C+F) und von sim(C):</translation>
    </message>
    <message>
        <source>Enrol participant</source>
        <translation>Teilnehmer aufnehmen</translation>
    </message>
    <message>
        <source>Optional note for the experimenter (for example the session slot).
Never write a name, initials or anything that identifies the person.</source>
        <translation>Optionale Notiz für den Versuchsleiter (zum Beispiel der Sitzungstermin).
Notieren Sie niemals Namen, Initialen oder andere Angaben, die die Person identifizieren.</translation>
    </message>
    <message>
        <source>Practice</source>
        <translation>Übung</translation>
    </message>
    <message>
        <source>Part %1 of 3</source>
        <translation>Teil %1 von 3</translation>
    </message>
    <message>
        <source>Consent</source>
        <translation>Einwilligung</translation>
    </message>
    <message>
        <source>Move the robot&apos;s left arm with your wrist. When the robot&apos;s right arm goes up, flex your wrist; when it goes down, relax. The robot learns to follow you. The buttons are off in this part.</source>
        <translation>Bewegen Sie den linken Arm des Roboters mit Ihrem Handgelenk. Wenn der rechte Arm des Roboters nach oben geht, beugen Sie das Handgelenk; wenn er nach unten geht, entspannen Sie es. Der Roboter lernt, Ihnen zu folgen. Die Tasten sind in diesem Teil ausgeschaltet.</translation>
    </message>
    <message>
        <source>Move the robot&apos;s left arm with your wrist, as before, and tell it how it is doing: press REWARD when it does well and PUNISH when it does badly.</source>
        <translation>Bewegen Sie den linken Arm des Roboters wie zuvor mit Ihrem Handgelenk und zeigen Sie ihm, wie gut er es macht: Drücken Sie BELOHNUNG, wenn er es gut macht, und BESTRAFUNG, wenn er es schlecht macht.</translation>
    </message>
    <message>
        <source>This time the robot gets its signal by itself: keep your wrist relaxed. Watch the robot and teach it with the buttons: REWARD when it does well, PUNISH when it does badly.</source>
        <translation>Diesmal erhält der Roboter sein Signal von selbst: Halten Sie Ihr Handgelenk entspannt. Beobachten Sie den Roboter und trainieren Sie ihn mit den Tasten: BELOHNUNG, wenn er es gut macht, BESTRAFUNG, wenn er es schlecht macht.</translation>
    </message>
    <message>
        <source>Well done!</source>
        <translation>Gut gemacht!</translation>
    </message>
    <message>
        <source>This part is over. Take a short break; the experimenter will start the next part when you are ready.</source>
        <translation>Dieser Teil ist beendet. Machen Sie eine kurze Pause; der Versuchsleiter startet den nächsten Teil, sobald Sie bereit sind.</translation>
    </message>
    <message>
        <source>Withdraw participant</source>
        <translation>Rücktritt des Teilnehmers</translation>
    </message>
    <message>
        <source>Withdraw %1? All of their runs, steps, presses and EMG will be deleted from the study database. Their consent record is kept with the date of withdrawal.</source>
        <translation>%1 aus der Studie nehmen? Alle Durchgänge, Schritte, Eingaben und EMG-Daten dieser Person werden aus der Studiendatenbank gelöscht. Der Einwilligungsdatensatz bleibt mit dem Datum des Rücktritts erhalten.</translation>
    </message>
    <message>
        <source>This cannot be undone. Type the code %1 to confirm:</source>
        <translation>Dies kann nicht rückgängig gemacht werden. Geben Sie zur Bestätigung den Code %1 ein:</translation>
    </message>
    <message>
        <source>Stopped after %1 runs: %2</source>
        <translation>Nach %1 Durchgängen abgebrochen: %2</translation>
    </message>
    <message>
        <source>Study database</source>
        <translation>Studiendatenbank</translation>
    </message>
    <message>
        <source>This window has no EMG source panel.</source>
        <translation>Dieses Fenster hat keinen Bereich „EMG-Quelle“.</translation>
    </message>
    <message>
        <source>Study: %1</source>
        <translation>Studie: %1</translation>
    </message>
    <message>
        <source>   Participant: %1, order %2</source>
        <translation>   Teilnehmer: %1, Reihenfolge %2</translation>
    </message>
    <message>
        <source>Practice over</source>
        <translation>Übung beendet</translation>
    </message>
    <message>
        <source>Thank you!</source>
        <translation>Vielen Dank!</translation>
    </message>
    <message>
        <source>Welcome</source>
        <translation>Willkommen</translation>
    </message>
    <message>
        <source>The practice is over. The experimenter will tell you what comes next.</source>
        <translation>Die Übung ist beendet. Der Versuchsleiter sagt Ihnen, wie es weitergeht.</translation>
    </message>
    <message>
        <source>All three parts are done. Thank you for taking part!</source>
        <translation>Alle drei Teile sind geschafft. Vielen Dank für Ihre Teilnahme!</translation>
    </message>
    <message>
        <source>The experimenter will start in a moment.</source>
        <translation>Der Versuchsleiter beginnt gleich.</translation>
    </message>
    <message>
        <source>Participant withdrawn</source>
        <translation>Teilnehmer zurückgetreten</translation>
    </message>
    <message>
        <source>Simulated participants</source>
        <translation>Simulierte Teilnehmende</translation>
    </message>
    <message>
        <source>Simulated participants to pilot first, each through C, C+F and F (0: none):</source>
        <translation>Simulierte Teilnehmende, die zuerst C, C+F und F durchlaufen (0: keine):</translation>
    </message>
    <message numerus="yes">
        <source>%n run(s) of simulated participants (%1) stored.</source>
        <translation>
            <numerusform>%n Durchgang simulierter Teilnehmender (%1) gespeichert.</numerusform>
            <numerusform>%n Durchgänge simulierter Teilnehmender (%1) gespeichert.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The pilot stopped after %n run(s): %1</source>
        <translation>
            <numerusform>Der Pilot hielt nach %n Durchgang an: %1</numerusform>
            <numerusform>Der Pilot hielt nach %n Durchgängen an: %1</numerusform>
        </translation>
    </message>
    <message>
        <source>The simulated conditions were not started.</source>
        <translation>Die simulierten Bedingungen wurden nicht gestartet.</translation>
    </message>
    <message>
        <source>Pilot cancelled.</source>
        <translation>Pilot abgebrochen.</translation>
    </message>
    <message numerus="yes">
        <source>%n simulated participant(s) of %1 piloted through C, C+F and F (%2 runs).</source>
        <translation>
            <numerusform>%n simulierte:r Teilnehmende:r aus %1 durch C, C+F und F geführt (%2 Durchgänge).</numerusform>
            <numerusform>%n simulierte Teilnehmende aus %1 durch C, C+F und F geführt (%2 Durchgänge).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n run(s) of sim(C+F) and sim(C) stored.</source>
        <translation>
            <numerusform>%n Durchgang von sim(C+F) und sim(C) gespeichert.</numerusform>
            <numerusform>%n Durchgänge von sim(C+F) und sim(C) gespeichert.</numerusform>
        </translation>
    </message>
</context>
</TS>
