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
    <message>
        <source>The accuracy limit (Cramér–Rao bound) is the smallest RMS error that any unbiased estimator can reach with these instruments and this measurement plan. It is computed from the model itself, not by Monte Carlo, so it has no confidence interval. Efficiency = limit / RMS error: 1 means the estimator uses all the information in the readings.

With gaussian errors it is a true lower bound. With uniform errors it is the bound of gaussian errors of the same σ (half-width/√3), a reference rather than a strict limit: an estimator may then come slightly below it.

In an isolated stage view the curve is the limit of the whole method, for reference: a stage fed the truth of the stages before it may go below it.</source>
        <translation>Межа точності (межа Крамера–Рао) — найменша СКП, якої може досягти будь-яка незміщена оцінка з цими приладами й цим планом вимірювань. Її обчислено з самої моделі, а не методом Монте-Карло, тож довірчого інтервалу вона не має. Ефективність = межа / СКП: 1 означає, що оцінка використовує всю інформацію вимірів.

Для гаусових похибок це справжня нижня межа. Для рівномірних — межа гаусових похибок з тим самим σ (півширина/√3), орієнтир, а не строга межа: оцінка може опинитися трохи нижче.

У поданні окремого етапу крива — межа всього методу, для порівняння: етап, якому дано істинні значення попередніх етапів, може опуститися нижче.</translation>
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
        <source>Same readings, better algebra, stage by stage</source>
        <translation>Ті самі виміри, краща алгебра, етап за етапом</translation>
    </message>
    <message>
        <source>All readings of all stages at once, with the angle errors' correlations taken into account; it reaches the accuracy limit. No isolated stage results.</source>
        <translation>Усі виміри всіх етапів разом, з урахуванням кореляцій кутових похибок; досягає межі точності. Без окремих результатів етапів.</translation>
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
    <message>
        <source>The &amp;accuracy limit…</source>
        <translation>&amp;Межа точності…</translation>
    </message>
    <message>
        <source>The accuracy limit</source>
        <translation>Межа точності</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Інструменти</translation>
    </message>
    <message>
        <source>Table copied to the clipboard, tab-separated (rows: %1)</source>
        <translation>Таблицю скопійовано в буфер обміну, через табуляцію (рядків: %1)</translation>
    </message>
    <message>
        <source>Scenario saved to %1</source>
        <translation>Сценарій збережено у %1</translation>
    </message>
    <message>
        <source>Results written to %1</source>
        <translation>Результати записано у %1</translation>
    </message>
</context>
<context>
    <name>compensim::widgets::BudgetChart</name>
    <message>
        <source>magnetometer ΔT</source>
        <translation>магнітометр ΔT</translation>
    </message>
    <message>
        <source>DFM angle ΔA</source>
        <translation>кут ДФМ ΔA</translation>
    </message>
    <message>
        <source>gyro ΔG</source>
        <translation>гірогоризонт ΔG</translation>
    </message>
    <message>
        <source>carrier motion (model error)</source>
        <translation>рух носія (похибка моделі)</translation>
    </message>
    <message>
        <source>The plan is unidentifiable, so there is no bound to split by source: %1</source>
        <translation>План не дає змоги визначити невідомі, тож немає межі, яку можна розкласти за джерелами: %1</translation>
    </message>
    <message>
        <source>This budget has no results for %1: run it with that estimator selected.</source>
        <translation>У цьому бюджеті немає результатів для %1: обчисліть його, вибравши цей оцінювач.</translation>
    </message>
    <message>
        <source>bound, all sources</source>
        <translation>межа, усі джерела</translation>
    </message>
    <message>
        <source>full run, all sources</source>
        <translation>повний розрахунок, усі джерела</translation>
    </message>
    <message>
        <source>bound, relative %</source>
        <translation>межа, відносна, %</translation>
    </message>
    <message>
        <source>relative RMS error, %</source>
        <translation>відносна СКП, %</translation>
    </message>
    <message>
        <source>quantity (chained: the whole method)</source>
        <translation>величина (ланцюжком: увесь метод)</translation>
    </message>
</context>
<context>
    <name>compensim::widgets::BudgetPanel</name>
    <message>
        <source>Budget</source>
        <translation>Бюджет похибок</translation>
    </message>
    <message>
        <source>Budget of %1: %2 trials per source, seed %3, %4 s</source>
        <translation>Бюджет %1: %2 випробувань на джерело, зерно %3, %4 с</translation>
    </message>
    <message>
        <source>Budget of %1 — the scenario has changed since; run the budget again.</source>
        <translation>Бюджет %1 — сценарій відтоді змінився; обчисліть бюджет знову.</translation>
    </message>
    <message>
        <source>Budget of %1 cancelled after %2 of %3 trials: an incomplete budget is not shown, since its sources would not share the same trials.</source>
        <translation>Бюджет %1 скасовано після %2 з %3 випробувань: неповний бюджет не показано, бо його джерела не мали б спільних випробувань.</translation>
    </message>
    <message>
        <source>The budget could not be run: %1</source>
        <translation>Бюджет не вдалося обчислити: %1</translation>
    </message>
    <message>
        <source>No budget yet: press Run budget to run each error source alone beside the full run.</source>
        <translation>Бюджету ще немає: натисніть «Обчислити бюджет», щоб запустити кожне джерело похибки окремо поряд із повним розрахунком.</translation>
    </message>
    <message>
        <source>Run budget</source>
        <translation>Обчислити бюджет</translation>
    </message>
    <message>
        <source>Runs the Monte Carlo once with all errors and once with each error source alone, with the same seed and trials.</source>
        <translation>Запускає Монте-Карло один раз з усіма похибками і по разу з кожним джерелом похибки окремо, з тим самим зерном і числом випробувань.</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Скасувати</translation>
    </message>
    <message>
        <source>Estimator:</source>
        <translation>Оцінювач:</translation>
    </message>
    <message>
        <source>Show:</source>
        <translation>Показати:</translation>
    </message>
    <message>
        <source>Monte Carlo</source>
        <translation>Монте-Карло</translation>
    </message>
    <message>
        <source>Bound</source>
        <translation>Межа</translation>
    </message>
    <message>
        <source>Each bar stacks the sources' shares of the error, so its height is their quadrature sum; the black tick is the full run with every source on. On a moving carrier, motion is the estimator's model error with every instrument error zero; the bound has no term for it.</source>
        <translation>Кожен стовпчик складається з часток джерел у похибці, тож його висота — їхня сума в квадратурі; чорна риска — повний розрахунок з усіма джерелами. На рухомому носії рух — це похибка моделі оцінювача за нульових похибок усіх приладів; у межі для нього немає члена.</translation>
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
    <message>
        <source>%1 — limit (Cramér–Rao bound)</source>
        <translation>%1 — межа (межа Крамера–Рао)</translation>
    </message>
    <message>
        <source>%1 — limit (Cramér–Rao bound)
%2 = %3
limit %4 %</source>
        <translation>%1 — межа (межа Крамера–Рао)
%2 = %3
межа %4 %</translation>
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
</context>
<context>
    <name>compensim::widgets::OptimizePanel</name>
    <message>
        <source>Best plan</source>
        <translation>Найкращий план</translation>
    </message>
    <message>
        <source>readings at most</source>
        <translation>відліків не більше</translation>
    </message>
    <message>
        <source>duration at most, s (ship)</source>
        <translation>тривалість не більше, с (судно)</translation>
    </message>
    <message>
        <source>accuracy limit (fast)</source>
        <translation>межа точності (швидко)</translation>
    </message>
    <message>
        <source>Monte Carlo RMS</source>
        <translation>СКП за Монте-Карло</translation>
    </message>
    <message>
        <source>field |(H, Z)|</source>
        <translation>поле |(H, Z)|</translation>
    </message>
    <message>
        <source>Budget:</source>
        <translation>Бюджет:</translation>
    </message>
    <message>
        <source>Objective:</source>
        <translation>Критерій:</translation>
    </message>
    <message>
        <source>Quantity:</source>
        <translation>Величина:</translation>
    </message>
    <message>
        <source>Estimator:</source>
        <translation>Оцінювач:</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>Шукати</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Скасувати</translation>
    </message>
    <message>
        <source>Use this plan</source>
        <translation>Застосувати цей план</translation>
    </message>
    <message>
        <source>rank</source>
        <translation>місце</translation>
    </message>
    <message>
        <source>objective, %</source>
        <translation>критерій, %</translation>
    </message>
    <message>
        <source>readings</source>
        <translation>відліки</translation>
    </message>
    <message>
        <source>duration, s</source>
        <translation>тривалість, с</translation>
    </message>
    <message>
        <source>Monte Carlo check, %</source>
        <translation>перевірка Монте-Карло, %</translation>
    </message>
    <message>
        <source>plan</source>
        <translation>план</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Правка</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Скасувати</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Повторити</translation>
    </message>
    <message>
        <source>The scenario's own plan ranks %1 of %2, objective %3 %, %4 readings.</source>
        <translation>Власний план сценарію посідає %1-е місце з %2, критерій %3 %, відліків: %4.</translation>
    </message>
    <message>
        <source>The scenario's own plan could not be scored: %1</source>
        <translation>Власний план сценарію не вдалося оцінити: %1</translation>
    </message>
    <message>
        <source>%1 candidates scored, %2 degenerate and %3 unidentifiable skipped, %4 s.</source>
        <translation>Оцінено кандидатів: %1; пропущено вироджених: %2, неідентифіковних: %3; %4 с.</translation>
    </message>
    <message>
        <source>The search was cancelled: these are the best plans found so far.</source>
        <translation>Пошук скасовано: це найкращі плани, знайдені до цього моменту.</translation>
    </message>
    <message>
        <source>Use plan %1</source>
        <translation>Застосування плану %1</translation>
    </message>
    <message>
        <source>These plans were found for %1 with other settings (object, truth, errors or trials): search again before using one.</source>
        <translation>Ці плани знайдено для %1 з іншими налаштуваннями (об'єкт, істинні значення, похибки чи кількість випробувань): перш ніж застосувати план, повторіть пошук.</translation>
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
    <message>
        <source>limit</source>
        <translation>межа</translation>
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
    <message>
        <source>limit, %</source>
        <translation>межа, %</translation>
    </message>
    <message>
        <source>efficiency</source>
        <translation>ефективність</translation>
    </message>
    <message>
        <source>%1 of %2 trials failed (%3 did not converge) and are left out of the statistics; an efficiency above 1 can come from leaving them out</source>
        <translation>%1 з %2 випробувань не вдалися (%3 не збіглися) й не входять до статистики; ефективність понад 1 може бути наслідком цього</translation>
    </message>
    <message>
        <source>%1 of %2 trials failed and are left out of the statistics; an efficiency above 1 can come from leaving them out</source>
        <translation>%1 з %2 випробувань не вдалися й не входять до статистики; ефективність понад 1 може бути наслідком цього</translation>
    </message>
    <message>
        <source>limit</source>
        <translation>межа</translation>
    </message>
    <message>
        <source>none: %1</source>
        <translation>немає: %1</translation>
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
    <message>
        <source>Run one Monte Carlo study of the scenario (F5 or Ctrl+R)</source>
        <translation>Одне дослідження Монте-Карло сценарію (F5 або Ctrl+R)</translation>
    </message>
    <message>
        <source>Run a study at every value of the sweep (Ctrl+Shift+R)</source>
        <translation>Дослідження для кожного значення розгортки (Ctrl+Shift+R)</translation>
    </message>
    <message>
        <source>Stop the computation between chunks of trials (Esc)</source>
        <translation>Зупинити обчислення між порціями випробувань (Esc)</translation>
    </message>
</context>
<context>
    <name>compensim::widgets::ScenarioModel</name>
    <message>
        <source>stage %1: %2</source>
        <translation>етап %1: %2</translation>
    </message>
    <message>
        <source>all stages: %1</source>
        <translation>усі етапи: %1</translation>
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