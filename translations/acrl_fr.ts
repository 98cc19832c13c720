<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR">
<context>
    <name>ArmOverlay</name>
    <message>
        <source>step %1 / %2</source>
        <translation>pas %1 / %2</translation>
    </message>
    <message>
        <source>step %1</source>
        <translation>pas %1</translation>
    </message>
</context>
<context>
    <name>FeedbackKeys</name>
    <message>
        <source>%1 has no key: press one.</source>
        <translation>Aucune touche pour %1&#xa0;: appuyez sur une touche.</translation>
    </message>
    <message>
        <source>%1 cannot be the %2 key: choose one key, not Esc, Tab or a modifier alone.</source>
        <translation>%1 ne peut pas être la touche %2&#xa0;: choisissez une seule touche, ni Esc, ni Tab, ni une touche de modification seule.</translation>
    </message>
    <message>
        <source>REWARD and PUNISH cannot share %1: neither would record a press. Choose another key for one of them.</source>
        <translation>RÉCOMPENSE et PUNITION ne peuvent pas partager %1&#xa0;: aucun des deux n&apos;enregistrerait d&apos;appui. Choisissez une autre touche pour l&apos;un d&apos;eux.</translation>
    </message>
    <message>
        <source>%1 is already the shortcut of &quot;%2&quot;: choose another key for %3.</source>
        <translation>%1 est déjà le raccourci de «&#xa0;%2&#xa0;»&#xa0;: choisissez une autre touche pour %3.</translation>
    </message>
    <message>
        <source>Click a field and press one key (Ctrl, Alt or Shift may be held with it). The two buttons need different keys, and not one of the application&apos;s shortcuts (%1). Backspace returns a field to its default; Tab moves on; Esc cancels.</source>
        <translation>Cliquez dans un champ et appuyez sur une touche (Ctrl, Alt ou Maj peuvent être maintenues en même temps). Les deux boutons doivent avoir des touches différentes, qui ne soient pas des raccourcis de l&apos;application (%1). Retour arrière rétablit la valeur par défaut d&apos;un champ&#xa0;; Tab passe au suivant&#xa0;; Esc annule.</translation>
    </message>
    <message>
        <source>REWARD</source>
        <translation>RÉCOMPENSE</translation>
    </message>
    <message>
        <source>PUNISH</source>
        <translation>PUNITION</translation>
    </message>
</context>
<context>
    <name>MyoError</name>
    <message>
        <source>No error.</source>
        <translation>Aucune erreur.</translation>
    </message>
    <message>
        <source>This computer has no Bluetooth adapter.</source>
        <translation>Cet ordinateur n&apos;a pas d&apos;adaptateur Bluetooth.</translation>
    </message>
    <message>
        <source>Bluetooth is switched off. Switch it on and try again.</source>
        <translation>Le Bluetooth est désactivé. Activez-le et réessayez.</translation>
    </message>
    <message>
        <source>The Bluetooth adapter could not scan.</source>
        <translation>L&apos;adaptateur Bluetooth n&apos;a pas pu lancer la recherche.</translation>
    </message>
    <message>
        <source>This program may not use Bluetooth (permission denied).</source>
        <translation>Ce programme n&apos;est pas autorisé à utiliser le Bluetooth (permission refusée).</translation>
    </message>
    <message>
        <source>No Myo armband found. Is it charged and near?</source>
        <translation>Aucun bracelet Myo trouvé. Est-il chargé et à proximité&#xa0;?</translation>
    </message>
    <message>
        <source>The armband refused the connection.</source>
        <translation>Le bracelet a refusé la connexion.</translation>
    </message>
    <message>
        <source>Connecting to the armband took too long.</source>
        <translation>La connexion au bracelet a pris trop de temps.</translation>
    </message>
    <message>
        <source>The device does not offer the Myo&apos;s services.</source>
        <translation>L&apos;appareil ne propose pas les services du Myo.</translation>
    </message>
    <message>
        <source>The armband did not confirm a command.</source>
        <translation>Le bracelet n&apos;a pas confirmé une commande.</translation>
    </message>
    <message>
        <source>The link to the armband was lost.</source>
        <translation>La liaison avec le bracelet a été perdue.</translation>
    </message>
    <message>
        <source>Unknown Bluetooth error.</source>
        <translation>Erreur Bluetooth inconnue.</translation>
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
        <translation>erreur d&apos;EMG</translation>
    </message>
    <message>
        <source>feedback count</source>
        <translation>nombre de rétroactions</translation>
    </message>
    <message>
        <source>rewards</source>
        <translation>récompenses</translation>
    </message>
    <message>
        <source>Friedman C, C+F, F</source>
        <translation>Friedman C, C+F, F</translation>
    </message>
    <message>
        <source>Wilcoxon %1 vs %2</source>
        <translation>Wilcoxon %1 contre %2</translation>
    </message>
    <message>
        <source>Power of %1 on %2, α = %3</source>
        <translation>Puissance de %1 sur %2, α = %3</translation>
    </message>
    <message>
        <source>%1 (null check)</source>
        <translation>%1 (contrôle sous l&apos;hypothèse nulle)</translation>
    </message>
    <message>
        <source>participants</source>
        <translation>participants</translation>
    </message>
    <message>
        <source>power (fraction of studies that reject)</source>
        <translation>puissance (part des études qui rejettent)</translation>
    </message>
    <message>
        <source>95 % Wilson interval</source>
        <translation>intervalle de Wilson à 95&#xa0;%</translation>
    </message>
    <message>
        <source>power</source>
        <translation>puissance</translation>
    </message>
    <message>
        <source>power %1</source>
        <translation>puissance %1</translation>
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
        <translation>ACRL Studio ne peut pas démarrer&#xa0;:
%1</translation>
    </message>
</context>
<context>
    <name>StudioOptions</name>
    <message>
        <source>Interactive actor-critic RL user studies: a learning robot arm, live plots, and the participant&apos;s EMG control and REWARD/PUNISH feedback.</source>
        <translation>Études utilisateur en apprentissage par renforcement acteur-critique interactif&#xa0;: un bras robotique qui apprend, des courbes en direct, ainsi que la commande EMG et la rétroaction RÉCOMPENSE/PUNITION du participant.</translation>
    </message>
    <message>
        <source>Study database file.</source>
        <translation>Fichier de la base de données de l&apos;étude.</translation>
    </message>
    <message>
        <source>Condition to preselect: C, CF, F, simCF, simC.</source>
        <translation>Condition à présélectionner&#xa0;: C, CF, F, simCF, simC.</translation>
    </message>
    <message>
        <source>EMG source: simulated, myo or file:PATH.</source>
        <translation>Source EMG&#xa0;: simulated, myo ou file:CHEMIN.</translation>
    </message>
    <message>
        <source>Language: en, fr or de.</source>
        <translation>Langue&#xa0;: en, fr ou de.</translation>
    </message>
    <message>
        <source>Seed of the first session.</source>
        <translation>Graine aléatoire de la première session.</translation>
    </message>
    <message>
        <source>Parameters file (key=value or JSON).</source>
        <translation>Fichier de paramètres (clé=valeur ou JSON).</translation>
    </message>
    <message>
        <source>Open the participant&apos;s window.</source>
        <translation>Ouvrir la fenêtre du participant.</translation>
    </message>
    <message>
        <source>Start the preselected session at once.</source>
        <translation>Démarrer immédiatement la session présélectionnée.</translation>
    </message>
    <message>
        <source>Quit this many seconds after starting.</source>
        <translation>Quitter ce nombre de secondes après le démarrage.</translation>
    </message>
    <message>
        <source>Save the main window (with --review, the review window) to this PNG before quitting.</source>
        <translation>Enregistrer la fenêtre principale (avec --review, la fenêtre de consultation) dans ce fichier PNG avant de quitter.</translation>
    </message>
    <message>
        <source>Print the step-timing summary when quitting.</source>
        <translation>Afficher le récapitulatif des durées de pas en quittant.</translation>
    </message>
    <message>
        <source>unknown condition &quot;%1&quot; (use one of %2)</source>
        <translation>condition inconnue «&#xa0;%1&#xa0;» (utilisez l&apos;une des suivantes&#xa0;: %2)</translation>
    </message>
    <message>
        <source>unknown EMG source &quot;%1&quot; (use simulated, myo or file:PATH)</source>
        <translation>source EMG inconnue «&#xa0;%1&#xa0;» (utilisez simulated, myo ou file:CHEMIN)</translation>
    </message>
    <message>
        <source>unknown language &quot;%1&quot; (use en, fr or de)</source>
        <translation>langue inconnue «&#xa0;%1&#xa0;» (utilisez en, fr ou de)</translation>
    </message>
    <message>
        <source>--seed wants a whole number, not &quot;%1&quot;</source>
        <translation>--seed attend un nombre entier, pas «&#xa0;%1&#xa0;»</translation>
    </message>
    <message>
        <source>--quit-after wants a positive number of seconds</source>
        <translation>--quit-after attend un nombre de secondes positif</translation>
    </message>
    <message>
        <source>Consent records file (kept apart from the study database).</source>
        <translation>Fichier des consentements (séparé de la base de données de l&apos;étude).</translation>
    </message>
    <message>
        <source>Open this study database in the review window only.</source>
        <translation>Ouvrir cette base de données d&apos;étude dans la fenêtre de consultation uniquement.</translation>
    </message>
    <message>
        <source>Override a parameter for this start, e.g. steps=300 (repeatable).</source>
        <translation>Remplacer un paramètre pour ce démarrage, p.&#xa0;ex. steps=300 (répétable).</translation>
    </message>
    <message>
        <source>The consent records need a file of their own, not the study database (%1). Give --consent another file, or choose another one in Preferences.</source>
        <translation>Le fichier des consentements doit être distinct de la base de données de l&apos;étude (%1). Indiquez un autre fichier avec --consent, ou choisissez-en un autre dans les Préférences.</translation>
    </message>
    <message>
        <source>--set wants KEY=VALUE, not &quot;%1&quot;</source>
        <translation>--set attend CLÉ=VALEUR, pas «&#xa0;%1&#xa0;»</translation>
    </message>
    <message>
        <source>Exit status: 0 done; 1 the application could not start (a database it may not use, say); 2 a usage error; 3 steps of a run could not be saved and were lost (--quit-after on a full disk), as the message on stderr says.
</source>
        <translation>Code de sortie&#xa0;: 0 terminé&#xa0;; 1 l&apos;application n&apos;a pas pu démarrer (une base de données qu&apos;elle ne peut pas utiliser, par exemple)&#xa0;; 2 une erreur d&apos;utilisation&#xa0;; 3 des pas d&apos;une passation n&apos;ont pas pu être enregistrés et sont perdus (--quit-after sur un disque plein), comme l&apos;indique le message sur stderr.
</translation>
    </message>
</context>
<context>
    <name>StudyFigures</name>
    <message>
        <source>MAE over time</source>
        <translation>MAE au cours du temps</translation>
    </message>
    <message>
        <source>window (%1 steps each)</source>
        <translation>fenêtre (de %1 pas chacune)</translation>
    </message>
    <message>
        <source>MAE per window (rad), mean ± SD</source>
        <translation>MAE par fenêtre (rad), moyenne ± ET</translation>
    </message>
    <message>
        <source>threshold %1 rad</source>
        <translation>seuil %1 rad</translation>
    </message>
    <message>
        <source>EMG over one window</source>
        <translation>EMG sur une fenêtre</translation>
    </message>
    <message>
        <source>position k in the window (steps)</source>
        <translation>position k dans la fenêtre (pas)</translation>
    </message>
    <message>
        <source>ideal EMG</source>
        <translation>EMG idéal</translation>
    </message>
    <message>
        <source>Feedback timing over the window</source>
        <translation>Répartition des rétroactions dans la fenêtre</translation>
    </message>
    <message>
        <source>target angle (rad)</source>
        <translation>angle cible (rad)</translation>
    </message>
    <message>
        <source>target angle</source>
        <translation>angle cible</translation>
    </message>
    <message>
        <source>MAE (rad)</source>
        <translation>MAE (rad)</translation>
    </message>
    <message>
        <source>EMG error by condition</source>
        <translation>Erreur EMG par condition</translation>
    </message>
    <message>
        <source>EMG error, mean |EMG − ideal| (0–1)</source>
        <translation>erreur EMG, moyenne de |EMG − idéal| (0–1)</translation>
    </message>
    <message>
        <source>presses per run</source>
        <translation>appuis par passation</translation>
    </message>
    <message>
        <source>condition</source>
        <translation>condition</translation>
    </message>
    <message>
        <source>median, quartiles, 1.5 IQR</source>
        <translation>médiane, quartiles, 1,5 EIQ</translation>
    </message>
    <message>
        <source>simulated run</source>
        <translation>passation simulée</translation>
    </message>
    <message>
        <source>MAE over the last %1 steps of a run</source>
        <translation>MAE sur les %1 derniers pas d’une passation</translation>
    </message>
    <message numerus="yes">
        <source>%n participants, a colour each</source>
        <translation>
            <numerusform>%n participant, une couleur chacun</numerusform>
            <numerusform>%n participants, une couleur chacun</numerusform>
        </translation>
    </message>
    <message>
        <source>EMG (0–1), median and IQR over runs</source>
        <translation>EMG (0–1), médiane et EIQ sur les passations</translation>
    </message>
    <message>
        <source>EMG (0–1), median and IQR over participants</source>
        <translation>EMG (0–1), médiane et EIQ sur les participants</translation>
    </message>
    <message numerus="yes">
        <source>%1, %n runs</source>
        <translation>
            <numerusform>%1, %n passation</numerusform>
            <numerusform>%1, %n passations</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1, %n participants</source>
        <translation>
            <numerusform>%1, %n participant</numerusform>
            <numerusform>%1, %n participants</numerusform>
        </translation>
    </message>
    <message>
        <source>Feedback timing: window %1 of %2 of the %3 run of %4</source>
        <translation>Répartition des rétroactions&#xa0;: fenêtre %1 sur %2 de la passation %3 de %4</translation>
    </message>
    <message>
        <source>presses per %1-step bin in a window</source>
        <translation>appuis par tranche de %1&#xa0;pas dans une fenêtre</translation>
    </message>
    <message>
        <source>rewards in this window: %1</source>
        <translation>récompenses dans cette fenêtre&#xa0;: %1</translation>
    </message>
    <message>
        <source>punishments: %1</source>
        <translation>punitions&#xa0;: %1</translation>
    </message>
    <message numerus="yes">
        <source>%1, mean of %n runs</source>
        <translation>
            <numerusform>%1, moyenne de %n passation</numerusform>
            <numerusform>%1, moyenne de %n passations</numerusform>
        </translation>
    </message>
    <message>
        <source>Feedback by condition: rewards, punishments</source>
        <translation>Rétroactions par condition&#xa0;: récompenses, punitions</translation>
    </message>
    <message>
        <source>rewards</source>
        <translation>récompenses</translation>
    </message>
    <message>
        <source>punishments</source>
        <translation>punitions</translation>
    </message>
    <message>
        <source>Feedback and MAE across runs</source>
        <translation>Rétroactions et MAE entre passations</translation>
    </message>
    <message>
        <source>Feedback and MAE across participants</source>
        <translation>Rétroactions et MAE entre participants</translation>
    </message>
    <message>
        <source>MAE over the last %1 steps (rad)</source>
        <translation>MAE sur les %1 derniers pas (rad)</translation>
    </message>
    <message>
        <source>n = %1</source>
        <translation>n = %1</translation>
    </message>
    <message>
        <source>%1 (%2): ρ = %3, p = %4</source>
        <translation>%1 (%2)&#xa0;: ρ = %3, p = %4</translation>
    </message>
    <message>
        <source>&lt; 0.001</source>
        <translation>&lt; 0,001</translation>
    </message>
    <message>
        <source>%1 (%2): not tested</source>
        <translation>%1 (%2)&#xa0;: non testé</translation>
    </message>
</context>
<context>
    <name>StudyLabels</name>
    <message>
        <source>Simbody physics</source>
        <translation>physique Simbody</translation>
    </message>
    <message>
        <source>kinematic ideal servo</source>
        <translation>servo cinématique idéal</translation>
    </message>
</context>
<context>
    <name>SweepFigures</name>
    <message>
        <source>MAE against %1</source>
        <translation>MAE en fonction de %1</translation>
    </message>
    <message>
        <source>MAE (rad), median and IQR over runs</source>
        <translation>MAE (rad), médiane et écart interquartile sur les passations</translation>
    </message>
    <message>
        <source>Median MAE (rad), %1</source>
        <translation>MAE médiane (rad), %1</translation>
    </message>
</context>
<context>
    <name>acrl::ui::AboutDialog</name>
    <message>
        <source>About ACRL Studio</source>
        <translation>À propos d&apos;ACRL Studio</translation>
    </message>
    <message>
        <source>&lt;h2&gt;ACRL Studio %1&lt;/h2&gt;&lt;p&gt;Interactive reinforcement-learning user studies: an actor-critic agent learns to move a simulated Nao robot&apos;s left elbow to mirror the right, from a participant&apos;s EMG control signal and their REWARD and PUNISH presses.&lt;/p&gt;&lt;p&gt;Reproduces Mathewson &amp;amp; Pilarski (2017), &lt;i&gt;Actor-Critic Reinforcement Learning with Simultaneous Human Control and Feedback&lt;/i&gt;.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;ACRL Studio %1&lt;/h2&gt;&lt;p&gt;Études utilisateur en apprentissage par renforcement interactif&#xa0;: un agent acteur-critique apprend à bouger le coude gauche d&apos;un robot Nao simulé en miroir du coude droit, à partir du signal de commande EMG d&apos;un participant et de ses appuis sur RÉCOMPENSE et PUNITION.&lt;/p&gt;&lt;p&gt;Reproduit Mathewson &amp;amp; Pilarski (2017), &lt;i&gt;Actor-Critic Reinforcement Learning with Simultaneous Human Control and Feedback&lt;/i&gt;.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Built with&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;Qt %1 (Widgets, Bluetooth, SQL): LGPL-3.0&lt;/li&gt;&lt;li&gt;QCustomPlot: GPL-3.0&lt;/li&gt;&lt;li&gt;Simbody: Apache-2.0&lt;/li&gt;&lt;li&gt;Eigen: MPL-2.0&lt;/li&gt;&lt;li&gt;Mesa OSMesa: MIT&lt;/li&gt;&lt;li&gt;SQLite: public domain&lt;/li&gt;&lt;/ul&gt;&lt;h3&gt;Data&lt;/h3&gt;&lt;p&gt;The robot model&apos;s Nao V5 arm values come from the Nao V5 URDF (the ROS nao_description package).&lt;/p&gt;&lt;p&gt;The test suite ships four recordings from the myo-readings-dataset, copyright (c) 2021 Aljaž Frančič, under the MIT licence.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Réalisé avec&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;Qt %1 (Widgets, Bluetooth, SQL)&#xa0;: LGPL-3.0&lt;/li&gt;&lt;li&gt;QCustomPlot&#xa0;: GPL-3.0&lt;/li&gt;&lt;li&gt;Simbody&#xa0;: Apache-2.0&lt;/li&gt;&lt;li&gt;Eigen&#xa0;: MPL-2.0&lt;/li&gt;&lt;li&gt;Mesa OSMesa&#xa0;: MIT&lt;/li&gt;&lt;li&gt;SQLite&#xa0;: domaine public&lt;/li&gt;&lt;/ul&gt;&lt;h3&gt;Données&lt;/h3&gt;&lt;p&gt;Les valeurs du bras Nao V5 du modèle de robot proviennent de l&apos;URDF du Nao V5 (paquet ROS nao_description).&lt;/p&gt;&lt;p&gt;La suite de tests inclut quatre enregistrements du myo-readings-dataset, copyright (c) 2021 Aljaž Frančič, sous licence MIT.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>acrl::ui::AnalysesPane</name>
    <message>
        <source>Study:</source>
        <translation>Étude&#xa0;:</translation>
    </message>
    <message>
        <source>Figures</source>
        <translation>Figures</translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation>Statistiques</translation>
    </message>
    <message>
        <source>The file holds no study to analyse.</source>
        <translation>Le fichier ne contient aucune étude à analyser.</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>Calcul…</translation>
    </message>
    <message>
        <source>Computing the analyses…</source>
        <translation>Calcul des analyses…</translation>
    </message>
    <message>
        <source>This study cannot be analysed: %1</source>
        <translation>Cette étude ne peut pas être analysée&#xa0;: %1</translation>
    </message>
    <message>
        <source>Cannot be analysed</source>
        <translation>Analyse impossible</translation>
    </message>
    <message>
        <source>Drawing…</source>
        <translation>Tracé…</translation>
    </message>
</context>
<context>
    <name>acrl::ui::ArmView</name>
    <message>
        <source>The arm view cannot be drawn: %1</source>
        <translation>Impossible d&apos;afficher la vue du bras&#xa0;: %1</translation>
    </message>
</context>
<context>
    <name>acrl::ui::ArmbandPage</name>
    <message>
        <source>4. Armband</source>
        <translation>4. Bracelet</translation>
    </message>
    <message>
        <source>For C and C+F the participant controls the robot with the Myo: in the main window&apos;s EMG source panel, scan, connect, and calibrate (5 s relaxed, then 5 s flexed). Condition F uses simulated EMG and needs no armband.</source>
        <translation>En C et C+F, le participant commande le robot avec le Myo&#xa0;: dans le panneau Source EMG de la fenêtre principale, cliquez successivement sur Rechercher, Connecter et Calibrer (5 s relâché, puis 5 s fléchi). La condition F utilise un EMG simulé et ne nécessite pas de bracelet.</translation>
    </message>
    <message>
        <source>Not a real participant signal: a simulated or recorded source is for piloting only. Choose the Myo armband for a participant.</source>
        <translation>Ce n&apos;est pas le signal d&apos;un vrai participant&#xa0;: une source simulée ou enregistrée ne sert qu&apos;aux essais pilotes. Choisissez le bracelet Myo pour un participant.</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>Suivant</translation>
    </message>
    <message>
        <source>The main window is set to %1, this participant&apos;s first part with their own control, so that its EMG source panel is in use.</source>
        <translation>La fenêtre principale est réglée sur %1, la première partie de ce participant où il commande lui-même le robot, afin que son panneau Source EMG soit actif.</translation>
    </message>
    <message>
        <source>Only F is left for this participant: no armband is needed (a practice would need one).</source>
        <translation>Il ne reste que F pour ce participant&#xa0;: aucun bracelet n&apos;est nécessaire (un entraînement en nécessiterait un).</translation>
    </message>
</context>
<context>
    <name>acrl::ui::CommentsPage</name>
    <message>
        <source>7. Comments</source>
        <translation>7. Commentaires</translation>
    </message>
    <message>
        <source>The participant&apos;s comments on the study, in their own words (optional). Do not write names.</source>
        <translation>Les commentaires du participant sur l&apos;étude, avec ses propres mots (facultatif). N&apos;écrivez aucun nom.</translation>
    </message>
    <message>
        <source>Save and finish</source>
        <translation>Enregistrer et terminer</translation>
    </message>
    <message>
        <source>Participant&apos;s comments</source>
        <translation>Commentaires du participant</translation>
    </message>
    <message>
        <source>In the participant&apos;s own words; never a name</source>
        <translation>Dans les mots du participant&#xa0;; jamais de nom</translation>
    </message>
</context>
<context>
    <name>acrl::ui::ConsentDialog</name>
    <message>
        <source>Consent: participant %1</source>
        <translation>Consentement&#xa0;: participant %1</translation>
    </message>
    <message>
        <source>Participant: tick each item</source>
        <translation>Participant&#xa0;: cochez chaque point</translation>
    </message>
    <message>
        <source>your full name</source>
        <translation>vos prénom et nom</translation>
    </message>
    <message>
        <source>Participant&apos;s name:</source>
        <translation>Nom du participant&#xa0;:</translation>
    </message>
    <message>
        <source>I, the experimenter, confirm that the participant read the form, asked any questions, and gave consent freely.</source>
        <translation>En tant qu&apos;expérimentateur, je confirme que le participant a lu le formulaire, a pu poser toutes ses questions et a donné librement son consentement.</translation>
    </message>
    <message>
        <source>The name is kept only in the consent file, never with the study data. Form version %1.</source>
        <translation>Le nom est conservé uniquement dans le fichier des consentements, jamais avec les données de l&apos;étude. Version du formulaire&#xa0;: %1.</translation>
    </message>
    <message>
        <source>Record consent</source>
        <translation>Enregistrer le consentement</translation>
    </message>
</context>
<context>
    <name>acrl::ui::ConsentPage</name>
    <message>
        <source>3. Consent</source>
        <translation>3. Consentement</translation>
    </message>
    <message>
        <source>Show the consent form…</source>
        <translation>Afficher le formulaire de consentement…</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>Suivant</translation>
    </message>
    <message>
        <source>Consent recorded for %1 (form version %2).</source>
        <translation>Consentement enregistré pour %1 (version du formulaire %2).</translation>
    </message>
    <message>
        <source>No consent yet for the current form. Show the form to the participant; no run can start without it.</source>
        <translation>Aucun consentement pour le formulaire actuel. Présentez le formulaire au participant&#xa0;; aucune passation ne peut démarrer sans son consentement.</translation>
    </message>
    <message>
        <source>The study&apos;s consent form cannot be read.</source>
        <translation>Impossible de lire le formulaire de consentement de l&apos;étude.</translation>
    </message>
</context>
<context>
    <name>acrl::ui::DonePage</name>
    <message>
        <source>8. Done</source>
        <translation>8. Terminé</translation>
    </message>
    <message>
        <source>Thank the participant. Their data is saved under their code.</source>
        <translation>Remerciez le participant. Ses données sont enregistrées sous son code.</translation>
    </message>
    <message>
        <source>Next participant</source>
        <translation>Participant suivant</translation>
    </message>
</context>
<context>
    <name>acrl::ui::EmgSourcePanel</name>
    <message>
        <source>Simulated participant</source>
        <translation>Participant simulé</translation>
    </message>
    <message>
        <source>Replay a recording</source>
        <translation>Rejouer un enregistrement</translation>
    </message>
    <message>
        <source>Myo armband</source>
        <translation>Bracelet Myo</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Parcourir…</translation>
    </message>
    <message>
        <source>Scan</source>
        <translation>Rechercher</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Connecter</translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation>Calibrer</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Déconnecter</translation>
    </message>
    <message>
        <source>Not connected.</source>
        <translation>Non connecté.</translation>
    </message>
    <message>
        <source>EMG source (conditions C and C+F)</source>
        <translation>Source EMG (conditions C et C+F)</translation>
    </message>
    <message>
        <source>myo-readings .txt or raw-EMG .csv file</source>
        <translation>Fichier myo-readings (.txt) ou EMG brut (.csv)</translation>
    </message>
    <message>
        <source>EMG recording</source>
        <translation>Enregistrement EMG</translation>
    </message>
    <message>
        <source>EMG recordings (*.txt *.csv);;All files (*)</source>
        <translation>Enregistrements EMG (*.txt *.csv);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>%1  %2  (%3 dBm)</source>
        <translation>%1  %2  (%3 dBm)</translation>
    </message>
    <message numerus="yes">
        <source>%n armband(s) found.</source>
        <translation>
            <numerusform>%n bracelet trouvé.</numerusform>
            <numerusform>%n bracelets trouvés.</numerusform>
        </translation>
    </message>
    <message>
        <source>the Myo panel closed</source>
        <translation>le panneau Myo a été fermé</translation>
    </message>
    <message>
        <source>Scanning for Myo armbands…</source>
        <translation>Recherche de bracelets Myo…</translation>
    </message>
    <message>
        <source>Streaming.</source>
        <translation>Acquisition en cours.</translation>
    </message>
    <message>
        <source>Streaming. Calibrate before a session.</source>
        <translation>Acquisition en cours. Calibrez avant une session.</translation>
    </message>
    <message>
        <source>Streaming again: resume the session (F6).</source>
        <translation>Acquisition rétablie&#xa0;: reprenez la session (F6).</translation>
    </message>
    <message>
        <source>Disconnected; the armband was left as found.</source>
        <translation>Déconnecté&#xa0;; le bracelet a été laissé dans son état initial.</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Connexion à %1…</translation>
    </message>
    <message>
        <source>the Myo was disconnected</source>
        <translation>le Myo a été déconnecté</translation>
    </message>
    <message>
        <source>Relax your forearm… %1</source>
        <translation>Relâchez votre avant-bras… %1</translation>
    </message>
    <message>
        <source>Flex your wrist and hold… %1</source>
        <translation>Fléchissez le poignet et maintenez… %1</translation>
    </message>
    <message>
        <source>Calibration failed: %1. Try again.</source>
        <translation>Échec de la calibration&#xa0;: %1. Réessayez.</translation>
    </message>
    <message>
        <source>Choose a recording to replay.</source>
        <translation>Choisissez un enregistrement à rejouer.</translation>
    </message>
    <message>
        <source>Cannot replay %1:
%2</source>
        <translation>Impossible de rejouer %1&#xa0;:
%2</translation>
    </message>
    <message>
        <source>Connect the Myo armband first (Scan, then Connect).</source>
        <translation>Connectez d&apos;abord le bracelet Myo (Rechercher, puis Connecter).</translation>
    </message>
    <message>
        <source>Calibrate the Myo armband first (5 s relaxed, then 5 s flexed).</source>
        <translation>Calibrez d&apos;abord le bracelet Myo (5 s relâché, puis 5 s fléchi).</translation>
    </message>
    <message>
        <source>EMG: simulated participant</source>
        <translation>EMG&#xa0;: participant simulé</translation>
    </message>
    <message>
        <source>EMG: recording %1</source>
        <translation>EMG&#xa0;: enregistrement %1</translation>
    </message>
    <message>
        <source>EMG: Myo not connected</source>
        <translation>EMG&#xa0;: Myo non connecté</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>acquisition</translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation>reconnexion</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>connexion</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>déconnecté</translation>
    </message>
    <message>
        <source>EMG: Myo %1, battery %2, %3 Hz, %4 lost, %5</source>
        <translation>EMG&#xa0;: Myo %1, batterie %2, %3 Hz, %4 perdus, %5</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>inconnue</translation>
    </message>
    <message>
        <source>The EMG source is used in C and C+F only: choose one of them as the condition to use the armband or a recording.</source>
        <translation>La source EMG ne sert qu&apos;en C et C+F&#xa0;: choisissez l&apos;une de ces conditions pour utiliser le bracelet ou un enregistrement.</translation>
    </message>
    <message>
        <source>Found %1; Connect now, or wait for the scan to list others.</source>
        <translation>Trouvé&#xa0;: %1&#xa0;; cliquez sur Connecter maintenant, ou attendez que la recherche en trouve d&apos;autres.</translation>
    </message>
    <message>
        <source>%1 The session paused itself; once the armband streams again, resume it (F6). Reconnecting…</source>
        <translation>%1 La session s&apos;est mise en pause&#xa0;; dès que le bracelet transmet à nouveau, reprenez-la (F6). Reconnexion…</translation>
    </message>
    <message>
        <source>%1 Reconnecting…</source>
        <translation>%1 Reconnexion…</translation>
    </message>
    <message>
        <source>Streaming again.</source>
        <translation>Acquisition rétablie.</translation>
    </message>
    <message>
        <source>%1 Stop the session (Shift+F5), then connect the armband again.</source>
        <translation>%1 Arrêtez la session (Maj+F5), puis reconnectez le bracelet.</translation>
    </message>
    <message>
        <source>Calibrated: rest %1, flexion %2 counts, separation d = %3. Ready.</source>
        <translation>Calibré&#xa0;: repos %1, flexion %2 unités brutes, séparation d = %3. Prêt.</translation>
    </message>
    <message>
        <source>Calibration refused: flexion does not stand out from rest (separation d = %1, at least %2 needed; rest %3, flexion %4 counts). Check that the armband sits snugly on the upper forearm, then calibrate again: relax completely while it says Relax, then flex the wrist firmly and hold.</source>
        <translation>Calibration refusée&#xa0;: la flexion ne se distingue pas du repos (séparation d = %1, au moins %2 requis&#xa0;; repos %3, flexion %4 unités brutes). Vérifiez que le bracelet est bien ajusté sur le haut de l&apos;avant-bras, puis calibrez à nouveau&#xa0;: relâchez complètement tant que «&#xa0;Relâchez&#xa0;» s&apos;affiche, puis fléchissez fermement le poignet et maintenez.</translation>
    </message>
    <message>
        <source>Not while a session runs: stop it first.</source>
        <translation>Impossible pendant une session&#xa0;: arrêtez-la d&apos;abord.</translation>
    </message>
    <message>
        <source>Scanning…</source>
        <translation>Recherche en cours…</translation>
    </message>
    <message>
        <source>Disconnect the armband first.</source>
        <translation>Déconnectez d&apos;abord le bracelet.</translation>
    </message>
    <message>
        <source>An armband is connected.</source>
        <translation>Un bracelet est connecté.</translation>
    </message>
    <message>
        <source>Scan first: Connect needs a listed armband.</source>
        <translation>Lancez d&apos;abord une recherche&#xa0;: Connecter nécessite un bracelet de la liste.</translation>
    </message>
    <message>
        <source>Calibrating…</source>
        <translation>Calibration en cours…</translation>
    </message>
    <message>
        <source>Connect the armband first.</source>
        <translation>Connectez d&apos;abord le bracelet.</translation>
    </message>
    <message>
        <source>No armband is connected.</source>
        <translation>Aucun bracelet n&apos;est connecté.</translation>
    </message>
    <message>
        <source>Myo armbands found</source>
        <translation>Bracelets Myo trouvés</translation>
    </message>
    <message>
        <source>The armbands Scan found: choose the participant&apos;s</source>
        <translation>Les bracelets trouvés par Rechercher&#xa0;: choisissez celui du participant</translation>
    </message>
</context>
<context>
    <name>acrl::ui::FeedbackPad</name>
    <message>
        <source>REWARD</source>
        <translation>RÉCOMPENSE</translation>
    </message>
    <message>
        <source>PUNISH</source>
        <translation>PUNITION</translation>
    </message>
    <message>
        <source>Reward the robot (+). Shortcut: %1</source>
        <translation>Récompenser le robot (+). Raccourci&#xa0;: %1</translation>
    </message>
    <message>
        <source>Punish the robot (−). Shortcut: %1</source>
        <translation>Punir le robot (−). Raccourci&#xa0;: %1</translation>
    </message>
</context>
<context>
    <name>acrl::ui::FigureCard</name>
    <message>
        <source>Open large</source>
        <translation>Agrandir</translation>
    </message>
    <message>
        <source>Save as…</source>
        <translation>Enregistrer sous…</translation>
    </message>
    <message>
        <source>Figure actions</source>
        <translation>Actions sur la figure</translation>
    </message>
    <message>
        <source>Open the figure large or save it as PNG, PDF or SVG</source>
        <translation>Agrandir la figure ou l’enregistrer en PNG, PDF ou SVG</translation>
    </message>
    <message>
        <source>There is no figure to save.</source>
        <translation>Il n’y a aucune figure à enregistrer.</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>Image PNG (*.png)</translation>
    </message>
    <message>
        <source>PDF document (*.pdf)</source>
        <translation>Document PDF (*.pdf)</translation>
    </message>
    <message>
        <source>SVG drawing (*.svg)</source>
        <translation>Dessin SVG (*.svg)</translation>
    </message>
    <message>
        <source>Save figure</source>
        <translation>Enregistrer la figure</translation>
    </message>
    <message>
        <source>Figure not saved</source>
        <translation>Figure non enregistrée</translation>
    </message>
</context>
<context>
    <name>acrl::ui::LivePlots</name>
    <message>
        <source>angle (rad)</source>
        <translation>angle (rad)</translation>
    </message>
    <message>
        <source>EMG (0–1)</source>
        <translation>EMG (0–1)</translation>
    </message>
    <message>
        <source>reward</source>
        <translation>récompense</translation>
    </message>
    <message>
        <source>step</source>
        <translation>pas</translation>
    </message>
    <message>
        <source>target ± threshold</source>
        <translation>cible ± seuil</translation>
    </message>
    <message>
        <source>target (right elbow)</source>
        <translation>cible (coude droit)</translation>
    </message>
    <message>
        <source>learner (left elbow)</source>
        <translation>apprenant (coude gauche)</translation>
    </message>
    <message>
        <source>in use</source>
        <translation>utilisé</translation>
    </message>
    <message>
        <source>ideal</source>
        <translation>idéal</translation>
    </message>
    <message>
        <source>Myo envelope</source>
        <translation>enveloppe Myo</translation>
    </message>
    <message>
        <source>MDP reward</source>
        <translation>récompense MDP</translation>
    </message>
    <message>
        <source>human reward (smeared)</source>
        <translation>récompense humaine (étalée dans le temps)</translation>
    </message>
    <message>
        <source>+ press</source>
        <translation>appui +</translation>
    </message>
    <message>
        <source>− press</source>
        <translation>appui −</translation>
    </message>
    <message>
        <source>intent μ ± σ</source>
        <translation>intention μ ± σ</translation>
    </message>
    <message>
        <source>intent μ</source>
        <translation>intention μ</translation>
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
        <translation>La condition de la prochaine session</translation>
    </message>
    <message>
        <source>Ready: press Start (F5) to run a %1 session.</source>
        <translation>Prêt&#xa0;: appuyez sur Démarrer (F5) pour lancer une session %1.</translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation>&amp;Démarrer</translation>
    </message>
    <message>
        <source>Start a new session (F5)</source>
        <translation>Démarrer une nouvelle session (F5)</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>&amp;Arrêter</translation>
    </message>
    <message>
        <source>End the session early (Shift+F5)</source>
        <translation>Arrêter la session prématurément (Maj+F5)</translation>
    </message>
    <message>
        <source>&amp;Participant window</source>
        <translation>Fenêtre du &amp;participant</translation>
    </message>
    <message>
        <source>&amp;Session</source>
        <translation>&amp;Session</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>A&amp;ffichage</translation>
    </message>
    <message>
        <source>S&amp;ettings</source>
        <translation>&amp;Paramètres</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Préférences…</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Aide</translation>
    </message>
    <message>
        <source>&amp;About ACRL Studio</source>
        <translation>À &amp;propos d&apos;ACRL Studio</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Session</translation>
    </message>
    <message>
        <source>Condition: </source>
        <translation>Condition&#xa0;: </translation>
    </message>
    <message>
        <source>Cannot start</source>
        <translation>Démarrage impossible</translation>
    </message>
    <message>
        <source>No EMG source is ready.</source>
        <translation>Aucune source EMG n&apos;est prête.</translation>
    </message>
    <message>
        <source>Still paused</source>
        <translation>Toujours en pause</translation>
    </message>
    <message>
        <source>The EMG source is not back yet: %1</source>
        <translation>La source EMG n&apos;est toujours pas rétablie&#xa0;: %1</translation>
    </message>
    <message>
        <source>Stop the session?</source>
        <translation>Arrêter la session&#xa0;?</translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation>&amp;Reprendre</translation>
    </message>
    <message>
        <source>Resume the session (F6)</source>
        <translation>Reprendre la session (F6)</translation>
    </message>
    <message>
        <source>Pause the session (F6)</source>
        <translation>Mettre la session en pause (F6)</translation>
    </message>
    <message>
        <source>Paused.</source>
        <translation>En pause.</translation>
    </message>
    <message>
        <source>Session complete: saved.</source>
        <translation>Session terminée&#xa0;: enregistrée.</translation>
    </message>
    <message>
        <source>Session stopped: saved as aborted.</source>
        <translation>Session arrêtée&#xa0;: enregistrée comme abandonnée.</translation>
    </message>
    <message>
        <source>Session failed: %1</source>
        <translation>Échec de la session&#xa0;: %1</translation>
    </message>
    <message>
        <source>This condition takes no feedback.</source>
        <translation>Cette condition ne prévoit pas de rétroaction.</translation>
    </message>
    <message>
        <source>Condition: %1</source>
        <translation>Condition&#xa0;: %1</translation>
    </message>
    <message>
        <source>Step %1/%2</source>
        <translation>Pas %1/%2</translation>
    </message>
    <message>
        <source>%1 elapsed, %2 left</source>
        <translation>%1 écoulé, %2 restant</translation>
    </message>
    <message>
        <source>MAE %1 rad (last window %2)</source>
        <translation>MAE %1 rad (dernière fenêtre %2)</translation>
    </message>
    <message>
        <source>Feedback: %1</source>
        <translation>Rétroactions&#xa0;: %1</translation>
    </message>
    <message>
        <source>EMG: simulated</source>
        <translation>EMG&#xa0;: simulé</translation>
    </message>
    <message>
        <source>EMG: none</source>
        <translation>EMG&#xa0;: aucune source</translation>
    </message>
    <message>
        <source>Saved: %1 steps</source>
        <translation>Enregistré&#xa0;: %1 pas</translation>
    </message>
    <message>
        <source>NOT SAVING: %1 (retrying; nothing is lost)</source>
        <translation>ENREGISTREMENT IMPOSSIBLE&#xa0;: %1 (nouvelle tentative&#xa0;; rien n&apos;est perdu)</translation>
    </message>
    <message>
        <source>The study database refused the run:
%1</source>
        <translation>La base de données de l&apos;étude a refusé la passation&#xa0;:
%1</translation>
    </message>
    <message>
        <source>S&amp;tudy</source>
        <translation>É&amp;tude</translation>
    </message>
    <message>
        <source>&amp;Run a study…</source>
        <translation>&amp;Lancer une étude…</translation>
    </message>
    <message>
        <source>Re&amp;view this database</source>
        <translation>&amp;Consulter cette base de données</translation>
    </message>
    <message>
        <source>Review &amp;another database…</source>
        <translation>Consulter une &amp;autre base de données…</translation>
    </message>
    <message>
        <source>&amp;Export to CSV…</source>
        <translation>&amp;Exporter en CSV…</translation>
    </message>
    <message>
        <source>The run is paused while you decide. Stopping saves it as aborted, with every step taken so far. Stop it?</source>
        <translation>La passation est en pause le temps de votre décision. Si vous l&apos;arrêtez, elle sera enregistrée comme abandonnée, avec tous les pas effectués jusqu&apos;ici. L&apos;arrêter&#xa0;?</translation>
    </message>
    <message>
        <source>Paused: see the EMG panel.</source>
        <translation>En pause&#xa0;: voir le panneau EMG.</translation>
    </message>
    <message>
        <source>Ready: set up the EMG source, then press Start (F5) to run a %1 session.</source>
        <translation>Prêt&#xa0;: configurez la source EMG, puis appuyez sur Démarrer (F5) pour lancer une session %1.</translation>
    </message>
    <message>
        <source>Paused: no EMG for %1 s. Resume (F6) once the armband streams again.</source>
        <translation>En pause&#xa0;: aucun signal EMG depuis %1 s. Reprenez (F6) dès que le bracelet transmet à nouveau.</translation>
    </message>
    <message>
        <source>Session stopped, the agent diverged: %1. Saved as diverged.</source>
        <translation>Session arrêtée, l&apos;agent a divergé&#xa0;: %1. Enregistrée comme divergente.</translation>
    </message>
    <message numerus="yes">
        <source>NOT SAVED: %n step(s) of the last run (%1); kept until you quit, which asks what to do with them</source>
        <translation>
            <numerusform>NON ENREGISTRÉ&#xa0;: %n pas de la dernière passation (%1)&#xa0;; conservé jusqu&apos;à ce que vous quittiez l&apos;application, qui vous demandera alors quoi en faire</numerusform>
            <numerusform>NON ENREGISTRÉS&#xa0;: %n pas de la dernière passation (%1)&#xa0;; conservés jusqu&apos;à ce que vous quittiez l&apos;application, qui vous demandera alors quoi en faire</numerusform>
        </translation>
    </message>
    <message>
        <source>Feedback: %1, budget: %2 left</source>
        <translation>Rétroactions&#xa0;: %1, budget&#xa0;: %2 restantes</translation>
    </message>
    <message>
        <source>Session message</source>
        <translation>Message de la session</translation>
    </message>
    <message>
        <source>Note saved at %1 (step %2).</source>
        <translation>Note enregistrée à %1 (pas %2).</translation>
    </message>
</context>
<context>
    <name>acrl::ui::NewStudyDialog</name>
    <message>
        <source>New study</source>
        <translation>Nouvelle étude</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Nom&#xa0;:</translation>
    </message>
    <message>
        <source>Study seed:</source>
        <translation>Graine aléatoire de l&apos;étude&#xa0;:</translation>
    </message>
    <message>
        <source>built-in form</source>
        <translation>formulaire intégré</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Parcourir…</translation>
    </message>
    <message>
        <source>Consent form</source>
        <translation>Formulaire de consentement</translation>
    </message>
    <message>
        <source>Markdown (*.md);;All files (*)</source>
        <translation>Markdown (*.md);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Consent form:</source>
        <translation>Formulaire de consentement&#xa0;:</translation>
    </message>
    <message>
        <source>%1 (the Nao&apos;s forearm, torque-limited)</source>
        <translation>%1 (l&apos;avant-bras du Nao, couple limité)</translation>
    </message>
    <message>
        <source>%1 (fast, as in batch sweeps)</source>
        <translation>%1 (rapide, comme pour les balayages en lot)</translation>
    </message>
    <message>
        <source>Arm:</source>
        <translation>Bras&#xa0;:</translation>
    </message>
    <message>
        <source>Type a name for the study.</source>
        <translation>Saisissez un nom pour l&apos;étude.</translation>
    </message>
    <message>
        <source>The study seed must be a whole number.</source>
        <translation>La graine aléatoire de l&apos;étude doit être un nombre entier.</translation>
    </message>
    <message>
        <source>The target: a ghost of the left arm where it should be</source>
        <translation>La cible&#xa0;: un fantôme du bras gauche là où il devrait être</translation>
    </message>
    <message>
        <source>The threshold band around the target</source>
        <translation>La bande de seuil autour de la cible</translation>
    </message>
    <message>
        <source>The agent&apos;s intent and uncertainty: an arc over μ ± σ</source>
        <translation>L&apos;intention et l&apos;incertitude de l&apos;agent&#xa0;: un arc sur μ ± σ</translation>
    </message>
    <message>
        <source>The live plots beside the robot</source>
        <translation>Les courbes en direct à côté du robot</translation>
    </message>
    <message>
        <source>The participant&apos;s window shows</source>
        <translation>La fenêtre du participant montre</translation>
    </message>
    <message>
        <source>Parameter %1, recorded with every run</source>
        <translation>Paramètre %1, enregistré avec chaque passation</translation>
    </message>
    <message>
        <source>unlimited</source>
        <translation>illimité</translation>
    </message>
    <message>
        <source> presses per run</source>
        <translation> appuis par passation</translation>
    </message>
    <message>
        <source>Parameter feedbackBudget: presses beyond it are refused and logged; the participant&apos;s window counts the presses left</source>
        <translation>Paramètre feedbackBudget&#xa0;: les appuis au-delà sont refusés et consignés&#xa0;; la fenêtre du participant compte les appuis restants</translation>
    </message>
    <message>
        <source>Feedback budget:</source>
        <translation>Budget de rétroactions&#xa0;:</translation>
    </message>
    <message>
        <source>Task</source>
        <translation>Tâche</translation>
    </message>
    <message>
        <source>proportional to the error (the paper&apos;s)</source>
        <translation>proportionnelle à l&apos;erreur (celle de l&apos;article)</translation>
    </message>
    <message>
        <source>constant</source>
        <translation>constante</translation>
    </message>
    <message>
        <source>Parameter punishment: what the reward gives outside the band, recorded with every run</source>
        <translation>Paramètre punishment&#xa0;: ce que donne la récompense hors de la bande, enregistré avec chaque passation</translation>
    </message>
    <message>
        <source>Punishment outside the band</source>
        <translation>Punition hors de la bande</translation>
    </message>
    <message>
        <source>Punishment outside the band:</source>
        <translation>Punition hors de la bande&#xa0;:</translation>
    </message>
    <message>
        <source>Parameter constantPunishment: with a constant punishment, the reward outside the band is minus this</source>
        <translation>Paramètre constantPunishment&#xa0;: avec une punition constante, la récompense hors de la bande vaut moins cette valeur</translation>
    </message>
    <message>
        <source>Constant punishment</source>
        <translation>Punition constante</translation>
    </message>
    <message>
        <source>Constant punishment:</source>
        <translation>Punition constante&#xa0;:</translation>
    </message>
    <message>
        <source>two set points (the paper&apos;s)</source>
        <translation>deux consignes (celles de l&apos;article)</translation>
    </message>
    <message>
        <source>several set points in turn</source>
        <translation>plusieurs consignes tour à tour</translation>
    </message>
    <message>
        <source>fluid, no set points</source>
        <translation>fluide, sans consigne</translation>
    </message>
    <message>
        <source>Parameter trajectory: how the right arm moves, recorded with every run</source>
        <translation>Paramètre trajectory&#xa0;: comment bouge le bras droit, enregistré avec chaque passation</translation>
    </message>
    <message>
        <source>Target motion</source>
        <translation>Mouvement de la cible</translation>
    </message>
    <message>
        <source>Target motion:</source>
        <translation>Mouvement de la cible&#xa0;:</translation>
    </message>
    <message>
        <source>Parameter setPoints: the angles visited in turn, one per half window, in radians, separated by commas (0.35,0.8,1.22)</source>
        <translation>Paramètre setPoints&#xa0;: les angles visités tour à tour, un par demi-fenêtre, en radians, séparés par des virgules (0.35,0.8,1.22)</translation>
    </message>
    <message>
        <source>Set points in radians</source>
        <translation>Consignes en radians</translation>
    </message>
    <message>
        <source>Set points (rad):</source>
        <translation>Consignes (rad)&#xa0;:</translation>
    </message>
    <message>
        <source>The parameters are refused: %1</source>
        <translation>Les paramètres sont refusés&#xa0;: %1</translation>
    </message>
    <message>
        <source>The study&apos;s name in the runner and the review</source>
        <translation>Le nom de l&apos;étude dans le déroulement et la consultation</translation>
    </message>
    <message>
        <source>The seed of the participants&apos; condition orders and runs</source>
        <translation>La graine des ordres de conditions et des passations des participants</translation>
    </message>
    <message>
        <source>A Markdown file; empty for the built-in form</source>
        <translation>Un fichier Markdown&#xa0;; vide pour le formulaire intégré</translation>
    </message>
    <message>
        <source>The simulated arm the participants train</source>
        <translation>Le bras simulé qu&apos;entraînent les participants</translation>
    </message>
</context>
<context>
    <name>acrl::ui::NoteBar</name>
    <message>
        <source>&amp;Note:</source>
        <translation>&amp;Note&#xa0;:</translation>
    </message>
    <message>
        <source>Write a &amp;note</source>
        <translation>Écrire une &amp;note</translation>
    </message>
    <message>
        <source>Note for the run&apos;s log, Enter to save</source>
        <translation>Note pour le journal de la passation, Entrée pour l&apos;enregistrer</translation>
    </message>
    <message>
        <source>A note on the run, stored with its step and time (%1). No names: it is study data. Enter saves it, Esc goes back to the session and keeps the text.</source>
        <translation>Une note sur la passation, enregistrée avec son pas et son heure (%1). Aucun nom&#xa0;: ce sont des données d&apos;étude. Entrée l&apos;enregistre, Échap revient à la session et garde le texte.</translation>
    </message>
    <message>
        <source>Note on the run</source>
        <translation>Note sur la passation</translation>
    </message>
    <message>
        <source>Stored with the run&apos;s step and time when you press Enter; Esc returns to the session</source>
        <translation>Enregistrée avec le pas et l&apos;heure de la passation quand vous appuyez sur Entrée&#xa0;; Échap revient à la session</translation>
    </message>
</context>
<context>
    <name>acrl::ui::PartPage</name>
    <message>
        <source>6. Parts</source>
        <translation>6. Parties</translation>
    </message>
    <message>
        <source>Show instructions</source>
        <translation>Afficher les consignes</translation>
    </message>
    <message>
        <source>Start part</source>
        <translation>Démarrer la partie</translation>
    </message>
    <message>
        <source>complete</source>
        <translation>terminée</translation>
    </message>
    <message>
        <source>to do</source>
        <translation>à faire</translation>
    </message>
    <message>
        <source>running</source>
        <translation>en cours</translation>
    </message>
    <message>
        <source>next</source>
        <translation>suivante</translation>
    </message>
    <message>
        <source>Part %1: %2 (%3)</source>
        <translation>Partie %1&#xa0;: %2 (%3)</translation>
    </message>
    <message>
        <source>Show the instructions of part %1 on the participant&apos;s window, then start it.</source>
        <translation>Affichez les consignes de la partie %1 dans la fenêtre du participant, puis démarrez-la.</translation>
    </message>
    <message>
        <source>Part %1 ended early; its run is saved as aborted. Its instructions are back on the participant&apos;s window: start it again when they are ready.</source>
        <translation>La partie %1 s&apos;est terminée prématurément&#xa0;; sa passation est enregistrée comme abandonnée. Ses consignes sont de nouveau affichées dans la fenêtre du participant&#xa0;: relancez-la quand le participant est prêt.</translation>
    </message>
    <message>
        <source>The instructions are on the participant&apos;s window. Start part %1 when they are ready.</source>
        <translation>Les consignes sont affichées dans la fenêtre du participant. Démarrez la partie %1 quand il est prêt.</translation>
    </message>
    <message>
        <source>Part %1 done: the participant&apos;s window shows a break. Show the instructions of part %2 when they are ready.</source>
        <translation>Partie %1 terminée&#xa0;: la fenêtre du participant affiche une pause. Affichez les consignes de la partie %2 quand il est prêt.</translation>
    </message>
    <message>
        <source>Start part %1</source>
        <translation>Démarrer la partie %1</translation>
    </message>
    <message>
        <source>Part %1 of %2: %3, %4</source>
        <translation>Partie %1 sur %2&#xa0;: %3, %4</translation>
    </message>
    <message>
        <source>Arm: %1 (the study&apos;s parameters).</source>
        <translation>Bras&#xa0;: %1 (paramètres de l&apos;étude).</translation>
    </message>
    <message>
        <source>Part %1 running: %2 left of %3.</source>
        <translation>Partie %1 en cours&#xa0;: reste %2 sur %3.</translation>
    </message>
</context>
<context>
    <name>acrl::ui::ParticipantPage</name>
    <message>
        <source>2. Participant</source>
        <translation>2. Participant</translation>
    </message>
    <message>
        <source>Enrol a new participant, or choose one to resume at their next unfinished part. Participants are known by a generated code only.</source>
        <translation>Inscrivez un nouveau participant, ou choisissez-en un pour reprendre à sa prochaine partie non terminée. Les participants ne sont identifiés que par un code généré.</translation>
    </message>
    <message>
        <source>Enrol new participant…</source>
        <translation>Inscrire un nouveau participant…</translation>
    </message>
    <message>
        <source>Withdraw…</source>
        <translation>Retirer…</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>Suivant</translation>
    </message>
    <message>
        <source>%1   order %2   %3%4</source>
        <translation>%1   ordre %2   %3%4</translation>
    </message>
    <message>
        <source>, next: part %1</source>
        <translation>, suivante&#xa0;: partie %1</translation>
    </message>
    <message>
        <source>No participant selected.</source>
        <translation>Aucun participant sélectionné.</translation>
    </message>
    <message>
        <source>Selected: %1, withdrawn.</source>
        <translation>Sélection&#xa0;: %1, retiré de l&apos;étude.</translation>
    </message>
    <message>
        <source>Selected: %1, order %2: every part done.</source>
        <translation>Sélection&#xa0;: %1, ordre %2&#xa0;: toutes les parties sont terminées.</translation>
    </message>
    <message>
        <source>Selected: %1, order %2, next: part %3.</source>
        <translation>Sélection&#xa0;: %1, ordre %2, suivante&#xa0;: partie %3.</translation>
    </message>
    <message>
        <source>Participants</source>
        <translation>Participants</translation>
    </message>
    <message>
        <source>The study&apos;s participants by code: choose one to go on</source>
        <translation>Les participants de l&apos;étude par code&#xa0;: choisissez-en un pour continuer</translation>
    </message>
</context>
<context>
    <name>acrl::ui::ParticipantWindow</name>
    <message>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <source>%1 presses left</source>
        <translation>%1 appuis restants</translation>
    </message>
    <message>
        <source>1 press left</source>
        <translation>1 appui restant</translation>
    </message>
    <message>
        <source>No presses left: the feedback budget is spent.</source>
        <translation>Plus aucun appui&#xa0;: le budget de rétroactions est épuisé.</translation>
    </message>
</context>
<context>
    <name>acrl::ui::PracticePage</name>
    <message>
        <source>5. Practice (optional)</source>
        <translation>5. Entraînement (facultatif)</translation>
    </message>
    <message>
        <source>Run practice</source>
        <translation>Lancer l&apos;entraînement</translation>
    </message>
    <message>
        <source>Run practice again</source>
        <translation>Relancer l&apos;entraînement</translation>
    </message>
    <message>
        <source>Continue</source>
        <translation>Continuer</translation>
    </message>
    <message>
        <source>Skip practice</source>
        <translation>Passer l&apos;entraînement</translation>
    </message>
    <message>
        <source>A C+F session of %1 (%2 steps) to get used to the armband and the buttons. It is stored as a practice run and left out of the analyses.</source>
        <translation>Une session C+F de %1 (%2 pas) pour se familiariser avec le bracelet et les boutons. Elle est enregistrée comme passation d&apos;entraînement et exclue des analyses.</translation>
    </message>
    <message>
        <source>The practice instructions are on the participant&apos;s window.</source>
        <translation>Les consignes de l&apos;entraînement sont affichées dans la fenêtre du participant.</translation>
    </message>
    <message>
        <source>Practice %1 done. Run it again, or continue.</source>
        <translation>Entraînement %1 terminé. Relancez-le ou continuez.</translation>
    </message>
    <message>
        <source>Practice %1 ended early. Run it again, or continue.</source>
        <translation>Entraînement %1 arrêté avant la fin. Relancez-le ou continuez.</translation>
    </message>
    <message>
        <source>Practice %1 running: %2 left.</source>
        <translation>Entraînement %1 en cours&#xa0;: reste %2.</translation>
    </message>
</context>
<context>
    <name>acrl::ui::PreferencesDialog</name>
    <message>
        <source>the default: %1</source>
        <translation>par défaut&#xa0;: %1</translation>
    </message>
    <message>
        <source>Preferences</source>
        <translation>Préférences</translation>
    </message>
    <message>
        <source>REWARD key:</source>
        <translation>Touche RÉCOMPENSE&#xa0;:</translation>
    </message>
    <message>
        <source>PUNISH key:</source>
        <translation>Touche PUNITION&#xa0;:</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Parcourir…</translation>
    </message>
    <message>
        <source>Study database</source>
        <translation>Base de données de l&apos;étude</translation>
    </message>
    <message>
        <source>Study databases (*.sqlite *.db)</source>
        <translation>Bases de données d&apos;étude (*.sqlite *.db)</translation>
    </message>
    <message>
        <source>Study database at start:</source>
        <translation>Base de données au démarrage&#xa0;:</translation>
    </message>
    <message>
        <source>In use now: %1. A change applies from the next start; an empty field opens the default.</source>
        <translation>En cours d&apos;utilisation&#xa0;: %1. Une modification prend effet au prochain démarrage&#xa0;; un champ vide ouvre la base par défaut.</translation>
    </message>
    <message>
        <source>The file the next start opens; empty for the default</source>
        <translation>Le fichier ouvert au prochain démarrage&#xa0;; vide pour celui par défaut</translation>
    </message>
    <message>
        <source>The system&apos;s</source>
        <translation>Celle du système</translation>
    </message>
    <message>
        <source>Language:</source>
        <translation>Langue&#xa0;:</translation>
    </message>
    <message>
        <source>A change applies from the next start; --language overrides it for one start.</source>
        <translation>Un changement s&apos;applique au prochain démarrage&#xa0;; --language le remplace pour un démarrage.</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Langue</translation>
    </message>
    <message>
        <source>The language of the windows from the next start; the system&apos;s by default</source>
        <translation>La langue des fenêtres à partir du prochain démarrage&#xa0;; celle du système par défaut</translation>
    </message>
</context>
<context>
    <name>acrl::ui::ReplayPane</name>
    <message>
        <source>Play</source>
        <translation>Lecture</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Run %1 has no logged steps (%2).</source>
        <translation>La passation %1 ne contient aucun pas enregistré (%2).</translation>
    </message>
    <message>
        <source>  &lt;b style=&apos;color:#b71c1c&apos;&gt;%1: %2&lt;/b&gt;</source>
        <translation>  &lt;b style=&apos;color:#b71c1c&apos;&gt;%1&#xa0;: %2&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Run %1, %2, %3 steps on the %8 arm. MAE over the last %9 steps %4 rad; EMG error %5; feedback %6; converged at %7.</source>
        <translation>Passation %1, %2, %3 pas (bras&#xa0;: %8). MAE sur les %9 derniers pas&#xa0;: %4 rad&#xa0;; erreur EMG %5&#xa0;; rétroactions %6&#xa0;; convergence&#xa0;: %7.</translation>
    </message>
    <message>
        <source>never</source>
        <translation>jamais</translation>
    </message>
    <message>
        <source>step %1</source>
        <translation>pas %1</translation>
    </message>
    <message>
        <source>unrecorded</source>
        <translation>non enregistré</translation>
    </message>
    <message>
        <source>step %1 / %2, %3 s</source>
        <translation>pas %1 / %2, %3 s</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>target</source>
        <translation>cible</translation>
    </message>
    <message>
        <source>band</source>
        <translation>bande</translation>
    </message>
    <message>
        <source>the agent&apos;s intent</source>
        <translation>l&apos;intention de l&apos;agent</translation>
    </message>
    <message>
        <source>plots</source>
        <translation>courbes</translation>
    </message>
    <message>
        <source>Participant saw: the arms only.</source>
        <translation>Le participant voyait&#xa0;: les bras seulement.</translation>
    </message>
    <message>
        <source>Participant saw: the arms, %1.</source>
        <translation>Le participant voyait&#xa0;: les bras, %1.</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Pas</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Temps</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Note</translation>
    </message>
    <message>
        <source>The run&apos;s notes; click one to go to its step</source>
        <translation>Les notes de la passation&#xa0;; cliquez sur l&apos;une d&apos;elles pour aller à son pas</translation>
    </message>
    <message>
        <source>Replay speed</source>
        <translation>Vitesse de relecture</translation>
    </message>
    <message>
        <source>How many times faster than the run the replay plays</source>
        <translation>Combien de fois plus vite que la passation la relecture défile</translation>
    </message>
    <message>
        <source>Replay position</source>
        <translation>Position de la relecture</translation>
    </message>
    <message>
        <source>The step the replay shows; the arrow keys step</source>
        <translation>Le pas affiché par la relecture&#xa0;; les flèches avancent pas à pas</translation>
    </message>
    <message>
        <source>Step %1: %2</source>
        <translation>Pas %1&#xa0;: %2</translation>
    </message>
</context>
<context>
    <name>acrl::ui::ReviewWindow</name>
    <message>
        <source>Review</source>
        <translation>Consultation</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <source>&amp;Open database…</source>
        <translation>&amp;Ouvrir une base de données…</translation>
    </message>
    <message>
        <source>Study database</source>
        <translation>Base de données de l&apos;étude</translation>
    </message>
    <message>
        <source>Study databases (*.sqlite *.db);;All files (*)</source>
        <translation>Bases de données d&apos;étude (*.sqlite *.db);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>Ouvrir un fichier &amp;récent</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(aucun)</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>&amp;Fermer</translation>
    </message>
    <message>
        <source>Runs and replay</source>
        <translation>Passations et relecture</translation>
    </message>
    <message>
        <source>%1 does not exist.</source>
        <translation>%1 n&apos;existe pas.</translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation>Impossible de lire %1&#xa0;: %2</translation>
    </message>
    <message>
        <source>%1

The file may be damaged or not a study database.</source>
        <translation>%1

Le fichier est peut-être endommagé, ou ce n&apos;est pas une base de données d&apos;étude.</translation>
    </message>
    <message>
        <source>Review: %1</source>
        <translation>Consultation&#xa0;: %1</translation>
    </message>
    <message>
        <source>Studies: %1</source>
        <translation>Études&#xa0;: %1</translation>
    </message>
    <message>
        <source>Parts of %1 cannot be read; the rest is shown.

%2</source>
        <translation>Certaines parties de %1 sont illisibles&#xa0;; le reste est affiché.

%2</translation>
    </message>
    <message>
        <source>Run %1: %2</source>
        <translation>Passation %1&#xa0;: %2</translation>
    </message>
    <message numerus="yes">
        <source>%n run(s).</source>
        <translation>
            <numerusform>%n passation.</numerusform>
            <numerusform>%n passations.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n problem(s) while reading.</source>
        <translation>
            <numerusform>%n problème de lecture.</numerusform>
            <numerusform>%n problèmes de lecture.</numerusform>
        </translation>
    </message>
    <message>
        <source>Run %1 cannot be read: %2</source>
        <translation>La passation %1 est illisible&#xa0;: %2</translation>
    </message>
    <message>
        <source>Analyses</source>
        <translation>Analyses</translation>
    </message>
    <message numerus="yes">
        <source>Computing the metrics of %n run(s)…</source>
        <translation>
            <numerusform>Calcul des mesures de %n passation…</numerusform>
            <numerusform>Calcul des mesures de %n passations…</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>acrl::ui::RunBrowser</name>
    <message>
        <source>Run</source>
        <translation>Passation</translation>
    </message>
    <message>
        <source>Condition</source>
        <translation>Condition</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Statut</translation>
    </message>
    <message>
        <source>Steps</source>
        <translation>Pas</translation>
    </message>
    <message>
        <source>MAE (rad)</source>
        <translation>MAE (rad)</translation>
    </message>
    <message>
        <source>EMG error</source>
        <translation>Erreur EMG</translation>
    </message>
    <message>
        <source>Feedback</source>
        <translation>Rétroactions</translation>
    </message>
    <message>
        <source>Converged at</source>
        <translation>Convergence au pas</translation>
    </message>
    <message>
        <source>Arm</source>
        <translation>Bras</translation>
    </message>
    <message>
        <source>The arm the run really ran: simbody (the simulated Nao) or kinematic (the ideal servo)</source>
        <translation>Le bras réellement utilisé par la passation&#xa0;: simbody (le Nao simulé) ou kinematic (le servo idéal)</translation>
    </message>
    <message>
        <source>planned</source>
        <translation>planifiée</translation>
    </message>
    <message>
        <source>running</source>
        <translation>en cours</translation>
    </message>
    <message>
        <source>complete</source>
        <translation>terminée</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>abandonnée</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>interrompue</translation>
    </message>
    <message>
        <source>diverged</source>
        <translation>divergente</translation>
    </message>
    <message>
        <source>the application ended during the run</source>
        <translation>l’application s’est arrêtée pendant la passation</translation>
    </message>
    <message>
        <source>stopped by the experimenter at step %1</source>
        <translation>arrêtée par l’expérimentateur au pas %1</translation>
    </message>
    <message>
        <source>Participant %1</source>
        <translation>Participant %1</translation>
    </message>
    <message>
        <source>Simulated runs</source>
        <translation>Passations simulées</translation>
    </message>
    <message>
        <source>Sessions outside a study</source>
        <translation>Sessions hors étude</translation>
    </message>
    <message>
        <source>#%1 (part %2)</source>
        <translation>#%1 (partie %2)</translation>
    </message>
    <message>
        <source>#%1</source>
        <translation>#%1</translation>
    </message>
    <message>
        <source> (practice)</source>
        <translation> (entraînement)</translation>
    </message>
    <message>
        <source>This run did not finish; what was logged is shown.</source>
        <translation>Cette passation ne s&apos;est pas terminée&#xa0;; les données enregistrées sont affichées.</translation>
    </message>
    <message>
        <source>computing…</source>
        <translation>calcul…</translation>
    </message>
    <message>
        <source>unreadable</source>
        <translation>illisible</translation>
    </message>
    <message>
        <source>never</source>
        <translation>jamais</translation>
    </message>
    <message>
        <source>counting…</source>
        <translation>comptage…</translation>
    </message>
    <message>
        <source>diverged at step %1 (%2 is not finite)</source>
        <translation>divergé au pas %1 (%2 n’est pas fini)</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>Passations</translation>
    </message>
    <message>
        <source>The database&apos;s runs by study and participant: choose one to replay it</source>
        <translation>Les passations de la base par étude et participant&#xa0;: choisissez-en une pour la relire</translation>
    </message>
</context>
<context>
    <name>acrl::ui::RunnerPage</name>
    <message>
        <source>‹ Back</source>
        <translation>‹ Retour</translation>
    </message>
    <message>
        <source>Not at this step.</source>
        <translation>Impossible à cette étape.</translation>
    </message>
    <message>
        <source>This is the first step.</source>
        <translation>C&apos;est la première étape.</translation>
    </message>
    <message>
        <source>Choose a study first, or create one.</source>
        <translation>Choisissez d&apos;abord une étude, ou créez-en une.</translation>
    </message>
    <message>
        <source>Enrol a participant, or choose one from the list, first.</source>
        <translation>Inscrivez d&apos;abord un participant, ou choisissez-en un dans la liste.</translation>
    </message>
    <message>
        <source>This participant has withdrawn.</source>
        <translation>Ce participant s&apos;est retiré de l&apos;étude.</translation>
    </message>
    <message>
        <source>No valid consent for this study&apos;s form: show the consent form first.</source>
        <translation>Aucun consentement valide pour le formulaire de cette étude&#xa0;: affichez d&apos;abord le formulaire de consentement.</translation>
    </message>
    <message>
        <source>The EMG source is not ready: connect and calibrate the Myo in the main window&apos;s EMG source panel.</source>
        <translation>La source EMG n&apos;est pas prête&#xa0;: connectez et calibrez le Myo dans le panneau Source EMG de la fenêtre principale.</translation>
    </message>
    <message>
        <source>A run is live: wait for it to end, or stop it in the main window.</source>
        <translation>Une passation est en cours&#xa0;: attendez qu&apos;elle se termine, ou arrêtez-la dans la fenêtre principale.</translation>
    </message>
    <message>
        <source>No run is live.</source>
        <translation>Aucune passation en cours.</translation>
    </message>
    <message>
        <source>Show this part&apos;s instructions to the participant first.</source>
        <translation>Affichez d&apos;abord les consignes de cette partie au participant.</translation>
    </message>
    <message>
        <source>The part before is recorded: it cannot be run again from here.</source>
        <translation>La partie précédente est enregistrée&#xa0;: elle ne peut pas être relancée d&apos;ici.</translation>
    </message>
    <message>
        <source>This participant&apos;s session is complete.</source>
        <translation>La session de ce participant est terminée.</translation>
    </message>
</context>
<context>
    <name>acrl::ui::SessionController</name>
    <message>
        <source>No condition chosen.</source>
        <translation>Aucune condition choisie.</translation>
    </message>
    <message numerus="yes">
        <source>The previous run&apos;s last %n step(s) are not saved yet: the study database cannot be written (%1). Free some space, or quit to save them elsewhere.</source>
        <translation>
            <numerusform>Il reste %n pas non encore enregistré à la fin de la passation précédente&#xa0;: impossible d&apos;écrire dans la base de données de l&apos;étude (%1). Libérez de l&apos;espace, ou quittez l&apos;application pour l&apos;enregistrer ailleurs.</numerusform>
            <numerusform>Il reste %n pas non encore enregistrés à la fin de la passation précédente&#xa0;: impossible d&apos;écrire dans la base de données de l&apos;étude (%1). Libérez de l&apos;espace, ou quittez l&apos;application pour les enregistrer ailleurs.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>acrl::ui::SimulatedRuns</name>
    <message>
        <source>Running sim(C+F) and sim(C)…</source>
        <translation>Exécution de sim(C+F) et de sim(C)…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message numerus="yes">
        <source>Piloting %n simulated participant(s) of %1…</source>
        <translation>
            <numerusform>Pilote de %n participant simulé de %1…</numerusform>
            <numerusform>Pilote de %n participants simulés de %1…</numerusform>
        </translation>
    </message>
    <message>
        <source>Population file…</source>
        <translation>Fichier de population…</translation>
    </message>
    <message>
        <source>Simulated participants</source>
        <translation>Participants simulés</translation>
    </message>
    <message>
        <source>Population the participants are drawn from:</source>
        <translation>Population dont les participants sont tirés&#xa0;:</translation>
    </message>
    <message>
        <source>Population file</source>
        <translation>Fichier de population</translation>
    </message>
    <message>
        <source>Population files (*.json)</source>
        <translation>Fichiers de population (*.json)</translation>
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
        <translation>Impossible d&apos;utiliser les paramètres&#xa0;:
%1</translation>
    </message>
    <message>
        <source>Cannot use the parameters (%1):
%2</source>
        <translation>Impossible d&apos;utiliser les paramètres (%1)&#xa0;:
%2</translation>
    </message>
    <message>
        <source>defaults</source>
        <translation>valeurs par défaut</translation>
    </message>
    <message>
        <source>Cannot open the study database %1:
%2</source>
        <translation>Impossible d&apos;ouvrir la base de données de l&apos;étude %1&#xa0;:
%2</translation>
    </message>
    <message>
        <source>Cannot open the consent records %1:
%2</source>
        <translation>Impossible d&apos;ouvrir le fichier des consentements %1&#xa0;:
%2</translation>
    </message>
    <message>
        <source>Interrupted runs</source>
        <translation>Passations interrompues</translation>
    </message>
    <message numerus="yes">
        <source>%n run(s) ended without being closed (the application stopped during them). They are marked interrupted; their steps up to the last second are kept.</source>
        <translation>
            <numerusform>%n passation s&apos;est terminée sans être clôturée (l&apos;application s&apos;est arrêtée pendant son déroulement). Elle est marquée comme interrompue&#xa0;; ses pas jusqu&apos;à la dernière seconde sont conservés.</numerusform>
            <numerusform>%n passations se sont terminées sans être clôturées (l&apos;application s&apos;est arrêtée pendant leur déroulement). Elles sont marquées comme interrompues&#xa0;; leurs pas jusqu&apos;à la dernière seconde sont conservés.</numerusform>
        </translation>
    </message>
    <message>
        <source>Export the study database to</source>
        <translation>Exporter la base de données de l&apos;étude vers</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportation</translation>
    </message>
    <message>
        <source>%1 already holds files. Replace the export files in it?</source>
        <translation>%1 contient déjà des fichiers. Remplacer les fichiers d&apos;exportation qui s&apos;y trouvent&#xa0;?</translation>
    </message>
    <message>
        <source>Exported %1 runs and %2 steps to %3.</source>
        <translation>%1 passations et %2 pas exportés vers %3.</translation>
    </message>
    <message>
        <source>Stop the run</source>
        <translation>Arrêter la passation</translation>
    </message>
    <message>
        <source>Keep running</source>
        <translation>Continuer la passation</translation>
    </message>
    <message>
        <source>

Participant %1 can resume later at part %2 of 3.</source>
        <translation>

Le participant %1 pourra reprendre plus tard à la partie %2 sur 3.</translation>
    </message>
    <message>
        <source>Quit during a run?</source>
        <translation>Quitter pendant une passation&#xa0;?</translation>
    </message>
    <message>
        <source>A run is live; it is paused while you decide. Quitting stops it and saves it as aborted, with every step taken so far.</source>
        <translation>Une passation est en cours&#xa0;; elle est en pause le temps de votre décision. Quitter l&apos;arrête et l&apos;enregistre comme abandonnée, avec tous les pas effectués jusqu&apos;ici.</translation>
    </message>
    <message>
        <source>Quit during a participant&apos;s session?</source>
        <translation>Quitter pendant la session d&apos;un participant&#xa0;?</translation>
    </message>
    <message>
        <source>Quit ACRL Studio now?</source>
        <translation>Quitter ACRL Studio maintenant&#xa0;?</translation>
    </message>
    <message>
        <source>Close the study runner during a part?</source>
        <translation>Fermer la conduite de l&apos;étude pendant une partie&#xa0;?</translation>
    </message>
    <message>
        <source>A part is live; it is paused while you decide. Closing the study runner stops it and saves it as aborted, with every step taken so far.</source>
        <translation>Une partie est en cours&#xa0;; elle est en pause le temps de votre décision. Fermer la conduite de l&apos;étude l&apos;arrête et l&apos;enregistre comme abandonnée, avec tous les pas effectués jusqu&apos;ici.</translation>
    </message>
    <message>
        <source>The study database cannot be opened for sessions here:
%1</source>
        <translation>Impossible d&apos;ouvrir ici la base de données de l&apos;étude pour mener des sessions&#xa0;:
%1</translation>
    </message>
    <message>
        <source>Open for review</source>
        <translation>Ouvrir en consultation</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Quitter</translation>
    </message>
    <message>
        <source>Consent records</source>
        <translation>Fichier des consentements</translation>
    </message>
    <message>
        <source>--autostart: the session did not start</source>
        <translation>--autostart&#xa0;: la session n&apos;a pas démarré</translation>
    </message>
    <message>
        <source>%1 of its %2 steps, %3 presses, %4 raw EMG samples and %5 notes</source>
        <translation>%1 de ses %2 pas, %3 appuis, %4 échantillons EMG bruts et %5 notes</translation>
    </message>
    <message>
        <source>Steps not saved</source>
        <translation>Pas non enregistrés</translation>
    </message>
    <message>
        <source>Run %1 has ended, but the study database could not take %2:
%3

They are only in memory. Retry once the disk has room, save the whole run to another file, or discard them knowingly.</source>
        <translation>La passation %1 est terminée, mais la base de données de l&apos;étude n&apos;a pas pu enregistrer %2&#xa0;:
%3

Ces données ne se trouvent qu&apos;en mémoire. Réessayez lorsque le disque aura de l&apos;espace libre, enregistrez toute la passation dans un autre fichier, ou supprimez-les en connaissance de cause.</translation>
    </message>
    <message>
        <source>Retry</source>
        <translation>Réessayer</translation>
    </message>
    <message>
        <source>Save to another file…</source>
        <translation>Enregistrer dans un autre fichier…</translation>
    </message>
    <message>
        <source>Discard them</source>
        <translation>Les supprimer</translation>
    </message>
    <message>
        <source>Don&apos;t quit</source>
        <translation>Ne pas quitter</translation>
    </message>
    <message>
        <source>Save the whole run to a new study database</source>
        <translation>Enregistrer toute la passation dans une nouvelle base de données d&apos;étude</translation>
    </message>
    <message>
        <source>Study databases (*.sqlite)</source>
        <translation>Bases de données d&apos;étude (*.sqlite)</translation>
    </message>
    <message>
        <source>The whole run (%1 steps) is saved as run %2 of %3.</source>
        <translation>La passation complète (%1 pas) est enregistrée comme passation %2 dans %3.</translation>
    </message>
    <message>
        <source>Run saved to another file</source>
        <translation>Passation enregistrée dans un autre fichier</translation>
    </message>
    <message>
        <source>The study database marks run %1 aborted, saying where it went.</source>
        <translation>La base de données de l&apos;étude marque la passation %1 comme abandonnée, en indiquant où elle a été enregistrée.</translation>
    </message>
    <message>
        <source>The study database could not take even the run&apos;s status: it will show run %1 as interrupted when it is next opened.</source>
        <translation>La base de données de l&apos;étude n&apos;a même pas pu enregistrer le statut de la passation&#xa0;: elle affichera la passation %1 comme interrompue à sa prochaine ouverture.</translation>
    </message>
    <message>
        <source>Run not saved</source>
        <translation>Passation non enregistrée</translation>
    </message>
    <message>
        <source>Cannot save the run to %1:
%2
Nothing was dropped.</source>
        <translation>Impossible d&apos;enregistrer la passation dans %1&#xa0;:
%2
Aucune donnée n&apos;a été supprimée.</translation>
    </message>
    <message>
        <source>run %1: %2 were not saved and were discarded</source>
        <translation>passation %1&#xa0;: %2 n&apos;ont pas été enregistrés et ont été supprimés</translation>
    </message>
    <message>
        <source>Steps discarded</source>
        <translation>Pas supprimés</translation>
    </message>
    <message>
        <source>Discarded %1 of run %2.</source>
        <translation>Supprimés de la passation %2&#xa0;: %1.</translation>
    </message>
    <message>
        <source>The study database marks the run aborted, naming what was lost.</source>
        <translation>La base de données de l&apos;étude marque la passation comme abandonnée, en indiquant ce qui a été perdu.</translation>
    </message>
    <message>
        <source>run %1: %2 were not saved (%3) and are lost; %4</source>
        <translation>passation %1&#xa0;: %2 n&apos;ont pas été enregistrés (%3) et sont perdus&#xa0;; %4</translation>
    </message>
    <message>
        <source>the run is marked aborted, naming what was lost</source>
        <translation>la passation est marquée comme abandonnée, avec mention de ce qui a été perdu</translation>
    </message>
    <message>
        <source>its status could not be written either, so the next start marks it interrupted</source>
        <translation>son statut n&apos;a pas pu être enregistré non plus, le prochain démarrage la marquera donc comme interrompue</translation>
    </message>
</context>
<context>
    <name>acrl::ui::StudyPage</name>
    <message>
        <source>1. Study</source>
        <translation>1. Étude</translation>
    </message>
    <message>
        <source>Choose the study, or create one. Its parameters are those of the main window, and are locked once the first participant starts.</source>
        <translation>Choisissez l&apos;étude ou créez-en une. Ses paramètres sont ceux de la fenêtre principale&#xa0;; ils sont verrouillés dès que le premier participant commence.</translation>
    </message>
    <message>
        <source>New study…</source>
        <translation>Nouvelle étude…</translation>
    </message>
    <message>
        <source>Run simulated conditions…</source>
        <translation>Lancer les conditions simulées…</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>Suivant</translation>
    </message>
    <message>
        <source>%1 (seed %2, parameters v%3)</source>
        <translation>%1 (graine %2, paramètres v%3)</translation>
    </message>
    <message>
        <source>Each part: %1 steps of %2 ms (%3). Arm: %4.</source>
        <translation>Chaque partie&#xa0;: %1 pas de %2 ms (%3). Bras&#xa0;: %4.</translation>
    </message>
    <message>
        <source>No study yet: create one.</source>
        <translation>Aucune étude&#xa0;: créez-en une.</translation>
    </message>
    <message>
        <source>Study</source>
        <translation>Étude</translation>
    </message>
    <message>
        <source>The study whose participants the runner enrols</source>
        <translation>L&apos;étude dont le déroulement inscrit les participants</translation>
    </message>
</context>
<context>
    <name>acrl::ui::StudyRunner</name>
    <message>
        <source>Study runner</source>
        <translation>Conduite de l&apos;étude</translation>
    </message>
    <message>
        <source>New study</source>
        <translation>Nouvelle étude</translation>
    </message>
    <message>
        <source>Consent form</source>
        <translation>Formulaire de consentement</translation>
    </message>
    <message>
        <source>Simulated conditions</source>
        <translation>Conditions simulées</translation>
    </message>
    <message>
        <source>Runs of sim(C+F) and of sim(C):</source>
        <translation>Nombre de passations de sim(C+F) et de sim(C)&#xa0;:</translation>
    </message>
    <message>
        <source>Enrol participant</source>
        <translation>Inscrire un participant</translation>
    </message>
    <message>
        <source>Optional note for the experimenter (for example the session slot).
Never write a name, initials or anything that identifies the person.</source>
        <translation>Note facultative pour l&apos;expérimentateur (par exemple le créneau de la session).
N&apos;écrivez jamais de nom, d&apos;initiales ni rien qui permette d&apos;identifier la personne.</translation>
    </message>
    <message>
        <source>Practice</source>
        <translation>Entraînement</translation>
    </message>
    <message>
        <source>Part %1 of 3</source>
        <translation>Partie %1 sur 3</translation>
    </message>
    <message>
        <source>Consent</source>
        <translation>Consentement</translation>
    </message>
    <message>
        <source>Move the robot&apos;s left arm with your wrist. When the robot&apos;s right arm goes up, flex your wrist; when it goes down, relax. The robot learns to follow you. The buttons are off in this part.</source>
        <translation>Déplacez le bras gauche du robot avec votre poignet. Quand le bras droit du robot monte, fléchissez le poignet&#xa0;; quand il descend, relâchez-le. Le robot apprend à vous suivre. Les boutons sont désactivés dans cette partie.</translation>
    </message>
    <message>
        <source>Move the robot&apos;s left arm with your wrist, as before, and tell it how it is doing: press REWARD when it does well and PUNISH when it does badly.</source>
        <translation>Déplacez le bras gauche du robot avec votre poignet, comme avant, et indiquez-lui s&apos;il s&apos;y prend bien&#xa0;: appuyez sur RÉCOMPENSE quand il fait bien et sur PUNITION quand il fait mal.</translation>
    </message>
    <message>
        <source>This time the robot gets its signal by itself: keep your wrist relaxed. Watch the robot and teach it with the buttons: REWARD when it does well, PUNISH when it does badly.</source>
        <translation>Cette fois, le robot reçoit son signal tout seul&#xa0;: gardez le poignet relâché. Observez le robot et guidez son apprentissage avec les boutons&#xa0;: RÉCOMPENSE quand il fait bien, PUNITION quand il fait mal.</translation>
    </message>
    <message>
        <source>Well done!</source>
        <translation>Bravo&#xa0;!</translation>
    </message>
    <message>
        <source>This part is over. Take a short break; the experimenter will start the next part when you are ready.</source>
        <translation>Cette partie est terminée. Faites une courte pause&#xa0;; l&apos;expérimentateur lancera la partie suivante dès que vous serez prêt(e).</translation>
    </message>
    <message>
        <source>Withdraw participant</source>
        <translation>Retrait du participant</translation>
    </message>
    <message>
        <source>Withdraw %1? All of their runs, steps, presses and EMG will be deleted from the study database. Their consent record is kept with the date of withdrawal.</source>
        <translation>Retirer %1 de l&apos;étude&#xa0;? Toutes ses passations, tous ses pas, appuis et données EMG seront supprimés de la base de données de l&apos;étude. Son consentement enregistré est conservé avec la date du retrait.</translation>
    </message>
    <message>
        <source>This cannot be undone. Type the code %1 to confirm:</source>
        <translation>Cette action est irréversible. Saisissez le code %1 pour confirmer&#xa0;:</translation>
    </message>
    <message>
        <source>Stopped after %1 runs: %2</source>
        <translation>Arrêt après %1 passations&#xa0;: %2</translation>
    </message>
    <message>
        <source>Study database</source>
        <translation>Base de données de l&apos;étude</translation>
    </message>
    <message>
        <source>This window has no EMG source panel.</source>
        <translation>Cette fenêtre n&apos;a pas de panneau Source EMG.</translation>
    </message>
    <message>
        <source>Study: %1</source>
        <translation>Étude&#xa0;: %1</translation>
    </message>
    <message>
        <source>   Participant: %1, order %2</source>
        <translation>   Participant&#xa0;: %1, ordre %2</translation>
    </message>
    <message>
        <source>Practice over</source>
        <translation>Entraînement terminé</translation>
    </message>
    <message>
        <source>Thank you!</source>
        <translation>Merci&#xa0;!</translation>
    </message>
    <message>
        <source>Welcome</source>
        <translation>Bienvenue</translation>
    </message>
    <message>
        <source>The practice is over. The experimenter will tell you what comes next.</source>
        <translation>L&apos;entraînement est terminé. L&apos;expérimentateur va vous indiquer la suite.</translation>
    </message>
    <message>
        <source>All three parts are done. Thank you for taking part!</source>
        <translation>Les trois parties sont terminées. Merci de votre participation&#xa0;!</translation>
    </message>
    <message>
        <source>The experimenter will start in a moment.</source>
        <translation>L&apos;expérimentateur va commencer dans un instant.</translation>
    </message>
    <message>
        <source>Participant withdrawn</source>
        <translation>Participant retiré de l&apos;étude</translation>
    </message>
    <message>
        <source>Simulated participants</source>
        <translation>Participants simulés</translation>
    </message>
    <message>
        <source>Simulated participants to pilot first, each through C, C+F and F (0: none):</source>
        <translation>Participants simulés à piloter d&apos;abord, chacun à travers C, C+F et F (0&#xa0;: aucun)&#xa0;:</translation>
    </message>
    <message numerus="yes">
        <source>%n run(s) of simulated participants (%1) stored.</source>
        <translation>
            <numerusform>%n passation de participants simulés (%1) enregistrée.</numerusform>
            <numerusform>%n passations de participants simulés (%1) enregistrées.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The pilot stopped after %n run(s): %1</source>
        <translation>
            <numerusform>Le pilote s&apos;est arrêté après %n passation&#xa0;: %1</numerusform>
            <numerusform>Le pilote s&apos;est arrêté après %n passations&#xa0;: %1</numerusform>
        </translation>
    </message>
    <message>
        <source>The simulated conditions were not started.</source>
        <translation>Les conditions simulées n&apos;ont pas été lancées.</translation>
    </message>
    <message>
        <source>Pilot cancelled.</source>
        <translation>Pilote annulé.</translation>
    </message>
    <message numerus="yes">
        <source>%n simulated participant(s) of %1 piloted through C, C+F and F (%2 runs).</source>
        <translation>
            <numerusform>%n participant simulé de %1 piloté à travers C, C+F et F (%2 passations).</numerusform>
            <numerusform>%n participants simulés de %1 pilotés à travers C, C+F et F (%2 passations).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n run(s) of sim(C+F) and sim(C) stored.</source>
        <translation>
            <numerusform>%n passation de sim(C+F) et sim(C) enregistrée.</numerusform>
            <numerusform>%n passations de sim(C+F) et sim(C) enregistrées.</numerusform>
        </translation>
    </message>
</context>
</TS>
