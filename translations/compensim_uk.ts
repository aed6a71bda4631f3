<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="uk_UA">
<context>
    <name>compensim::Choices</name>
    <message>
        <source>small object (UAV), still carrier</source>
        <translation>малий об'єкт (БПЛА), нерухомий носій</translation>
    </message>
    <message>
        <source>large object (ship), moving carrier</source>
        <translation>великий об'єкт (судно), рухомий носій</translation>
    </message>
    <message>
        <source>ramp: j = j0 + ωt</source>
        <translation>лінійний: j = j0 + ωt</translation>
    </message>
    <message>
        <source>roll: j = j0 + A sin(2πt/T)</source>
        <translation>хитавиця: j = j0 + A sin(2πt/T)</translation>
    </message>
    <message>
        <source>uniform (value = ± half-width)</source>
        <translation>рівномірний (значення = ± півширина)</translation>
    </message>
    <message>
        <source>gaussian (value = σ)</source>
        <translation>гаусів (значення = σ)</translation>
    </message>
</context>
<context>
    <name>compensim::FieldLabels</name>
    <message>
        <source>Earth field H</source>
        <translation>МПЗ, складова H</translation>
    </message>
    <message>
        <source>Earth field Z</source>
        <translation>МПЗ, складова Z</translation>
    </message>
    <message>
        <source>Carrier Poisson parameter a</source>
        <translation>Параметр Пуассона об'єкта a</translation>
    </message>
    <message>
        <source>Carrier hard iron P</source>
        <translation>Магнітотверде залізо об'єкта P</translation>
    </message>
    <message>
        <source>DFM Poisson parameter aₘ</source>
        <translation>Параметр Пуассона ДФМ aₘ</translation>
    </message>
    <message>
        <source>DFM hard iron Pₘ</source>
        <translation>Магнітотверде залізо ДФМ Pₘ</translation>
    </message>
    <message>
        <source>Reference field Xₛ</source>
        <translation>Еталонне поле Xₛ</translation>
    </message>
    <message>
        <source>Magnetometer error ΔT</source>
        <translation>Похибка магнітометра ΔT</translation>
    </message>
    <message>
        <source>DFM angle error ΔA</source>
        <translation>Похибка кута ДФМ ΔA</translation>
    </message>
    <message>
        <source>Gyro-horizon error ΔG</source>
        <translation>Похибка гірогоризонту ΔG</translation>
    </message>
    <message>
        <source>Stage-1 α from</source>
        <translation>Етап 1: α від</translation>
    </message>
    <message>
        <source>Stage-1 α to</source>
        <translation>Етап 1: α до</translation>
    </message>
    <message>
        <source>Stage-1 α step</source>
        <translation>Етап 1: крок α</translation>
    </message>
    <message>
        <source>Carrier angle j</source>
        <translation>Кут об'єкта j</translation>
    </message>
    <message>
        <source>Stage-2 α from</source>
        <translation>Етап 2: α від</translation>
    </message>
    <message>
        <source>Stage-2 α to</source>
        <translation>Етап 2: α до</translation>
    </message>
    <message>
        <source>Stage-2 α step</source>
        <translation>Етап 2: крок α</translation>
    </message>
    <message>
        <source>Stage-3 j from</source>
        <translation>Етап 3: j від</translation>
    </message>
    <message>
        <source>Stage-3 j to</source>
        <translation>Етап 3: j до</translation>
    </message>
    <message>
        <source>Stage-3 j step</source>
        <translation>Етап 3: крок j</translation>
    </message>
    <message>
        <source>DFM park angle</source>
        <translation>Кут стоянки ДФМ</translation>
    </message>
    <message>
        <source>Carrier rate ω</source>
        <translation>Швидкість об'єкта ω</translation>
    </message>
    <message>
        <source>DFM-to-carrier rate ratio</source>
        <translation>Відношення швидкостей ДФМ і об'єкта</translation>
    </message>
    <message>
        <source>Roll amplitude</source>
        <translation>Амплітуда хитавиці</translation>
    </message>
    <message>
        <source>Roll period</source>
        <translation>Період хитавиці</translation>
    </message>
    <message>
        <source>Trials</source>
        <translation>Кількість випробувань</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Зерно генератора</translation>
    </message>
    <message>
        <source>chained (whole method)</source>
        <translation>ланцюжок (весь метод)</translation>
    </message>
    <message>
        <source>stage 1 isolated</source>
        <translation>етап 1 окремо</translation>
    </message>
    <message>
        <source>stage 2 isolated</source>
        <translation>етап 2 окремо</translation>
    </message>
    <message>
        <source>stage 3 isolated</source>
        <translation>етап 3 окремо</translation>
    </message>
</context>
<context>
    <name>compensim::Panels</name>
    <message>
        <source>Monte Carlo</source>
        <translation>Монте-Карло</translation>
    </message>
    <message>
        <source>Object</source>
        <translation>Об'єкт</translation>
    </message>
    <message>
        <source>Carrier</source>
        <translation>Носій</translation>
    </message>
    <message>
        <source>Motion profile</source>
        <translation>Закон руху</translation>
    </message>
    <message>
        <source>Truth</source>
        <translation>Істинні значення</translation>
    </message>
    <message>
        <source>Instrument errors</source>
        <translation>Похибки вимірювачів</translation>
    </message>
    <message>
        <source>Distribution</source>
        <translation>Розподіл</translation>
    </message>
    <message>
        <source>Plan, stage 1: DFM turns, no source</source>
        <translation>План, етап 1: ДФМ обертається, без джерела</translation>
    </message>
    <message>
        <source>Plan, stage 2: source off and on</source>
        <translation>План, етап 2: джерело вимкнене і ввімкнене</translation>
    </message>
    <message>
        <source>Plan, stage 3: carrier turns, DFM parked</source>
        <translation>План, етап 3: об'єкт повертається, ДФМ зупинена</translation>
    </message>
</context>
<context>
    <name>compensim::gui::MainWindow</name>
    <message>
        <source>&amp;New</source>
        <translation>&amp;Новий</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Відкрити…</translation>
    </message>
    <message>
        <source>Open scenario</source>
        <translation>Відкрити сценарій</translation>
    </message>
    <message>
        <source>Scenario files (*.json);;All files (*)</source>
        <translation>Файли сценаріїв (*.json);;Усі файли (*)</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Зберегти</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Зберегти &amp;як…</translation>
    </message>
    <message>
        <source>Export results as &amp;CSV…</source>
        <translation>Експорт результатів у &amp;CSV…</translation>
    </message>
    <message>
        <source>Export results as &amp;JSON…</source>
        <translation>Експорт результатів у &amp;JSON…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Вихід</translation>
    </message>
    <message>
        <source>&amp;About compensim</source>
        <translation>&amp;Про compensim</translation>
    </message>
    <message>
        <source>About compensim</source>
        <translation>Про compensim</translation>
    </message>
    <message>
        <source>compensim: Monte Carlo accuracy studies of V. A. Blednov's method of finding the Earth's magnetic field components aboard a moving ferromagnetic carrier (Nelepov &amp; Meleshko, 2015).</source>
        <translation>compensim: дослідження точності методом Монте-Карло для методу В. А. Бледнова визначення компонентів магнітного поля Землі на рухомому феромагнітному об'єкті (Нелепов і Мелешко, 2015).</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Файл</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>&amp;Останні файли</translation>
    </message>
    <message>
        <source>&amp;Presets</source>
        <translation>&amp;Шаблони</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Мова</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Довідка</translation>
    </message>
    <message>
        <source>Error vs parameter</source>
        <translation>Похибка від параметра</translation>
    </message>
    <message>
        <source>3-D surface</source>
        <translation>3-D поверхня</translation>
    </message>
    <message>
        <source>Results table</source>
        <translation>Таблиця результатів</translation>
    </message>
    <message>
        <source>Fix the marked fields first: %1</source>
        <translation>Спершу виправте позначені поля: %1</translation>
    </message>
    <message>
        <source>Choose at least one estimator.</source>
        <translation>Оберіть хоча б один алгоритм оцінювання.</translation>
    </message>
    <message>
        <source>Run is off: the plan is degenerate for %1, %2</source>
        <translation>Розрахунок недоступний: план вироджений для %1, %2</translation>
    </message>
    <message>
        <source>Sweep is off: %1</source>
        <translation>Розгортка недоступна: %1</translation>
    </message>
    <message>
        <source>%1 is not a valid scenario:
%2</source>
        <translation>%1 не є коректним сценарієм:
%2</translation>
    </message>
    <message>
        <source>Save scenario</source>
        <translation>Зберегти сценарій</translation>
    </message>
    <message>
        <source>Cannot write %1</source>
        <translation>Не вдається записати %1</translation>
    </message>
    <message>
        <source>Scenario files (*.json)</source>
        <translation>Файли сценаріїв (*.json)</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Незбережені зміни</translation>
    </message>
    <message>
        <source>The scenario has unsaved changes. Save them?</source>
        <translation>Сценарій має незбережені зміни. Зберегти їх?</translation>
    </message>
    <message>
        <source>Export results</source>
        <translation>Експорт результатів</translation>
    </message>
    <message>
        <source>No results yet: press Run or Sweep.</source>
        <translation>Результатів ще немає: натисніть «Запустити» або «Розгортка».</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
</context>
<context>
    <name>compensim::widgets::ErrorPlot</name>
    <message>
        <source>Relative RMS error, %</source>
        <translation>Відносна СКП, %</translation>
    </message>
    <message>
        <source>degenerate</source>
        <translation>вироджений</translation>
    </message>
    <message>
        <source>%1 = %2
error %3 %</source>
        <translation>%1 = %2
похибка %3 %</translation>
    </message>
    <message>
        <source>%1 — %2
%3 = %4
RMS error %5 % (95 % CI %6…%7 %)</source>
        <translation>%1 — %2
%3 = %4
СКП %5 % (95 % ДІ %6…%7 %)</translation>
    </message>
    <message>
        <source>not computed</source>
        <translation>не обчислено</translation>
    </message>
</context>
<context>
    <name>compensim::widgets::MonteCarloPanel</name>
    <message>
        <source>Worker threads</source>
        <translation>Робочі потоки</translation>
    </message>
    <message>
        <source>all cores (%1)</source>
        <translation>усі ядра (%1)</translation>
    </message>
    <message>
        <source>Results never depend on the thread count.</source>
        <translation>Результати не залежать від кількості потоків.</translation>
    </message>
    <message>
        <source>Estimators</source>
        <translation>Алгоритми оцінювання</translation>
    </message>
    <message>
        <source>The paper's three-stage algorithm, literally</source>
        <translation>Триетапний алгоритм статті, дослівно</translation>
    </message>
    <message>
        <source>The paper's variant: Pₘ from the 0° and 180° outputs</source>
        <translation>Варіант статті: Pₘ з вимірів при 0° і 180°</translation>
    </message>
    <message>
        <source>Same readings, better algebra (METHOD.md §3)</source>
        <translation>Ті самі виміри, краща алгебра (METHOD.md §3)</translation>
    </message>
</context>
<context>
    <name>compensim::widgets::PlotPanel</name>
    <message>
        <source>Save plot</source>
        <translation>Зберегти графік</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation>Зображення PNG (*.png);;Рисунок SVG (*.svg);;Документ PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Cannot write %1</source>
        <translation>Не вдається записати %1</translation>
    </message>
    <message>
        <source>log y</source>
        <translation>лог. y</translation>
    </message>
    <message>
        <source>Save plot…</source>
        <translation>Зберегти графік…</translation>
    </message>
    <message>
        <source>No sweep yet.

In the Sweep panel (bottom left) pick a parameter, say the stage-1 α step,
give its values, e.g. 15, 30, 45, 60, 75, and press Sweep: every value runs a Monte Carlo
study, and the error of each quantity appears here against that parameter.</source>
        <translation>Розгортки ще немає.

У панелі «Розгортка» (ліворуч унизу) виберіть параметр, скажімо крок α етапу 1,
задайте його значення, напр. 15, 30, 45, 60, 75, і натисніть «Розгортка»: для кожного значення
виконується дослідження Монте-Карло, і тут з'являється похибка кожної величини залежно від параметра.</translation>
    </message>
    <message>
        <source>The latest computation is a single run: its numbers are in the Results table.

Press Sweep to plot the error against a parameter here.</source>
        <translation>Останнє обчислення — одиничний розрахунок: його числа в «Таблиці результатів».

Натисніть «Розгортка», щоб побачити тут похибку залежно від параметра.</translation>
    </message>
</context>
<context>
    <name>compensim::widgets::ResultModel</name>
    <message>
        <source>Run of %1, cancelled: %2 of %3 trials, seed %4, %5 s</source>
        <translation>Розрахунок %1 скасовано: %2 з %3 випробувань, зерно %4, %5 с</translation>
    </message>
    <message>
        <source>Run of %1: %2 trials, seed %3, %4 s</source>
        <translation>Розрахунок %1: %2 випробувань, зерно %3, %4 с</translation>
    </message>
    <message>
        <source>Sweep of %1, running: %2 of %3 points, %4 trials each, seed %5</source>
        <translation>Розгортка %1 триває: %2 з %3 точок, по %4 випробувань, зерно %5</translation>
    </message>
    <message>
        <source>Sweep of %1, cancelled: %2 of %3 points computed, %4 trials each, seed %5, %6 s</source>
        <translation>Розгортку %1 скасовано: обчислено %2 з %3 точок, по %4 випробувань, зерно %5, %6 с</translation>
    </message>
    <message>
        <source>Sweep of %1: %2 points, %3 trials each, seed %4, %5 s</source>
        <translation>Розгортка %1: %2 точок, по %3 випробувань, зерно %4, %5 с</translation>
    </message>
    <message>
        <source>No results yet: press Run or Sweep.</source>
        <translation>Результатів ще немає: натисніть «Запустити» або «Розгортка».</translation>
    </message>
    <message>
        <source>Results of %1 — the scenario has changed since; run again.</source>
        <translation>Результати для %1 — відтоді сценарій змінився; запустіть розрахунок знову.</translation>
    </message>
    <message>
        <source>Run cancelled: %1 of %2 trials in %3 s</source>
        <translation>Розрахунок скасовано: %1 з %2 випробувань за %3 с</translation>
    </message>
    <message>
        <source>Run finished: %1 trials in %2 s</source>
        <translation>Розрахунок завершено: %1 випробувань за %2 с</translation>
    </message>
    <message>
        <source>Sweep cancelled: %1 of %2 points computed in %3 s</source>
        <translation>Розгортку скасовано: обчислено %1 з %2 точок за %3 с</translation>
    </message>
    <message>
        <source>Sweep finished: %1 points in %2 s</source>
        <translation>Розгортку завершено: %1 точок за %2 с</translation>
    </message>
</context>
<context>
    <name>compensim::widgets::ResultsPanel</name>
    <message>
        <source>degenerate plan: %1</source>
        <translation>вироджений план: %1</translation>
    </message>
    <message>
        <source>estimator</source>
        <translation>алгоритм</translation>
    </message>
    <message>
        <source>view</source>
        <translation>вигляд</translation>
    </message>
    <message>
        <source>quantity</source>
        <translation>величина</translation>
    </message>
    <message>
        <source>true</source>
        <translation>істинне</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>середнє</translation>
    </message>
    <message>
        <source>bias</source>
        <translation>зсув</translation>
    </message>
    <message>
        <source>std</source>
        <translation>СКВ</translation>
    </message>
    <message>
        <source>rel. RMS, %</source>
        <translation>відн. СКП, %</translation>
    </message>
    <message>
        <source>95 % CI low, %</source>
        <translation>95 % ДІ, нижня, %</translation>
    </message>
    <message>
        <source>95 % CI high, %</source>
        <translation>95 % ДІ, верхня, %</translation>
    </message>
    <message>
        <source>Copy table</source>
        <translation>Копіювати таблицю</translation>
    </message>
    <message>
        <source>The sweep point whose results the table shows</source>
        <translation>Точка розгортки, результати якої показує таблиця</translation>
    </message>
    <message>
        <source>Copy the table to the clipboard, tab-separated, with full precision</source>
        <translation>Копіювати таблицю в буфер обміну, з табуляціями, з повною точністю</translation>
    </message>
    <message>
        <source>%1 (not computed)</source>
        <translation>%1 (не обчислено)</translation>
    </message>
    <message>
        <source>%1 (cancelled after %2 of %3 trials)</source>
        <translation>%1 (скасовано після %2 з %3 випробувань)</translation>
    </message>
    <message>
        <source>not computed: the sweep was cancelled before this point ran</source>
        <translation>не обчислено: розгортку скасовано раніше, ніж дійшло до цієї точки</translation>
    </message>
</context>
<context>
    <name>compensim::widgets::RunBar</name>
    <message>
        <source>%1 / %2 trials, %3 s left</source>
        <translation>%1 / %2 випробувань, залишилось %3 с</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Запустити</translation>
    </message>
    <message>
        <source>One Monte Carlo study of the scenario</source>
        <translation>Одне дослідження сценарію методом Монте-Карло</translation>
    </message>
    <message>
        <source>Sweep</source>
        <translation>Розгортка</translation>
    </message>
    <message>
        <source>A study at every value of the sweep parameter(s)</source>
        <translation>Дослідження для кожного значення параметра(ів) розгортки</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Скасувати</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>очікування</translation>
    </message>
    <message>
        <source>%1 / %2 trials, done</source>
        <translation>%1 / %2 випробувань, завершено</translation>
    </message>
    <message>
        <source>%1 / %2 trials, cancelled</source>
        <translation>%1 / %2 випробувань, скасовано</translation>
    </message>
</context>
<context>
    <name>compensim::widgets::ScenarioModel</name>
    <message>
        <source>stage %1: %2</source>
        <translation>етап %1: %2</translation>
    </message>
</context>
<context>
    <name>compensim::widgets::SurfacePanel</name>
    <message>
        <source>Save 3-D view</source>
        <translation>Зберегти 3-D вигляд</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>Зображення PNG (*.png)</translation>
    </message>
    <message>
        <source>Cannot write %1</source>
        <translation>Не вдається записати %1</translation>
    </message>
    <message>
        <source> error, %</source>
        <translation>, похибка, %</translation>
    </message>
    <message>
        <source>Save 3-D view…</source>
        <translation>Зберегти 3-D вигляд…</translation>
    </message>
    <message>
        <source>Run a sweep with a second parameter to see the error surface here.</source>
        <translation>Запустіть розгортку з другим параметром, щоб побачити тут поверхню похибки.</translation>
    </message>
    <message>
        <source>Estimator</source>
        <translation>Алгоритм</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Величина</translation>
    </message>
</context>
<context>
    <name>compensim::widgets::SweepAxisEditor</name>
    <message>
        <source>values v1, v2, …</source>
        <translation>значення v1, v2, …</translation>
    </message>
    <message>
        <source>range from:to:step</source>
        <translation>діапазон від:до:крок</translation>
    </message>
    <message>
        <source>e.g. 15, 30, 45, 60</source>
        <translation>напр. 15, 30, 45, 60</translation>
    </message>
    <message>
        <source>e.g. 15:75:15</source>
        <translation>напр. 15:75:15</translation>
    </message>
    <message>
        <source>one value: %1</source>
        <translation>одне значення: %1</translation>
    </message>
    <message>
        <source>values: %1 (%2 … %3)</source>
        <translation>значень: %1 (%2 … %3)</translation>
    </message>
</context>
<context>
    <name>compensim::widgets::SweepPanel</name>
    <message>
        <source>The second parameter repeats the first.</source>
        <translation>Другий параметр повторює перший.</translation>
    </message>
    <message>
        <source>Sweep</source>
        <translation>Розгортка</translation>
    </message>
    <message>
        <source>Error against a plan or instrument parameter, as in the paper: every value runs the whole Monte Carlo study. A second parameter gives a surface.</source>
        <translation>Похибка залежно від параметра плану чи вимірювача, як у статті: для кожного значення виконується повне дослідження Монте-Карло. Другий параметр дає поверхню.</translation>
    </message>
    <message>
        <source>Second parameter (surface)</source>
        <translation>Другий параметр (поверхня)</translation>
    </message>
</context>
</TS>